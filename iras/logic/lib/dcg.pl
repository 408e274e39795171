% dcg.pl -- phrase/2,3 and expand_term/2 (after SWI-Prolog's boot/dcg.pl and boot/expand.pl).
% The translation itself is iras/logic/dcg.py (dcg_translate_rule/2, '$dcg_body'/4).

phrase(G, L) :-
    phrase(G, L, []).

phrase(G, L, R) :-
    '$dcg_list_or_partial'(L),
    '$dcg_list_or_partial'(R),
    '$dcg_body'(G, S0, S, Body),
    S0 = L,
    S = R,
    call(Body).

expand_term(T, X) :-
    var(T), !,
    X = T.
expand_term(T, X) :-
    current_predicate(term_expansion/2),
    term_expansion(T, X0), !,
    X = X0.
expand_term((H --> B), X) :- !,
    dcg_translate_rule((H --> B), (XH :- XB)),
    expand_goal(XB, XB1),
    X = (XH :- XB1).
expand_term(T, T).

% expand_goal(+G, -X): goal_expansion/2 through the control constructs (100 rounds at most).
expand_goal(G, X) :-
    '$expand_goal'(G, 100, X).

'$expand_goal'(G, _, X) :-
    var(G), !,
    X = G.
'$expand_goal'((A, B), N, (X, Y)) :- !,
    '$expand_goal'(A, N, X),
    '$expand_goal'(B, N, Y).
'$expand_goal'((A ; B), N, (X ; Y)) :- !,
    '$expand_goal'(A, N, X),
    '$expand_goal'(B, N, Y).
'$expand_goal'((A -> B), N, (X -> Y)) :- !,
    '$expand_goal'(A, N, X),
    '$expand_goal'(B, N, Y).
'$expand_goal'((A *-> B), N, (X *-> Y)) :- !,
    '$expand_goal'(A, N, X),
    '$expand_goal'(B, N, Y).
'$expand_goal'(\+ A, N, \+ X) :- !,
    '$expand_goal'(A, N, X).
'$expand_goal'(G, N, X) :-
    N > 0,
    current_predicate(goal_expansion/2),
    goal_expansion(G, G1), !,
    N1 is N - 1,
    '$expand_goal'(G1, N1, X).
'$expand_goal'(G, _, G).

'$append'([], L, L).
'$append'([H|T], L, [H|R]) :-
    '$append'(T, L, R).
