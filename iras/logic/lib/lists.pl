% lists.pl -- list predicates of the iras logic engine library (after SWI-Prolog's library(lists)).
% Deterministic helpers with a fast Python version (length/2, reverse/2, msort/2, sum_list/2,
% nth0/nth1 with a bound index, memberchk/2, last/2, ...) are built-ins; this file holds the
% nondeterministic and higher-order ones.

append([], L, L).
append([H|T], L, [H|R]) :-
    append(T, L, R).

append(ListOfLists, List) :-
    '$append_lists'(ListOfLists, List).

'$append_lists'([], []).
'$append_lists'([L|Ls], As) :-
    append(L, Ws, As),
    '$append_lists'(Ls, Ws).

member(X, [Y|Ys]) :-
    '$member'(Ys, X, Y).

'$member'(_, X, X).
'$member'([Y|Ys], X, _) :-
    '$member'(Ys, X, Y).

select(X, [Head|Tail], Rest) :-
    '$select3'(Tail, Head, X, Rest).

'$select3'(Tail, Head, Head, Tail).
'$select3'([Head2|Tail], Head, X, [Head|Rest]) :-
    '$select3'(Tail, Head2, X, Rest).

selectchk(Elem, List, Rest) :-
    select(Elem, List, Rest0), !,
    Rest = Rest0.

select(X, Xs, Y, Ys) :-
    '$select4'(Xs, X, Y, Ys).

'$select4'([X|T], X, Y, [Y|T]).
'$select4'([H|T], X, Y, [H|T2]) :-
    '$select4'(T, X, Y, T2).

subtract([], _, []).
subtract([E|T], D, R) :-
    memberchk(E, D), !,
    subtract(T, D, R).
subtract([H|T], D, [H|R]) :-
    subtract(T, D, R).

intersection([], _, []).
intersection([X|T], L, Intersect) :-
    (   memberchk(X, L)
    ->  Intersect = [X|R],
        intersection(T, L, R)
    ;   intersection(T, L, Intersect)
    ).

union([], L, L).
union([H|T], L, R) :-
    memberchk(H, L), !,
    union(T, L, R).
union([H|T], L, [H|R]) :-
    union(T, L, R).

delete([], _, []).
delete([Elem|Tail], Del, Result) :-
    (   \+ Elem \= Del
    ->  delete(Tail, Del, Result)
    ;   Result = [Elem|Tail1],
        delete(Tail, Del, Tail1)
    ).

nth0(Index, List, Elem) :-
    integer(Index), !,
    Index >= 0,
    '$nth_det'(Index, List, Elem).
nth0(Index, List, Elem) :-
    var(Index), !,
    '$nth_gen'(List, Elem, 0, Index).
nth0(Index, _, _) :-
    throw(error(type_error(integer, Index), context(nth0/3, _))).

nth1(Index, List, Elem) :-
    integer(Index), !,
    Index0 is Index - 1,
    Index0 >= 0,
    '$nth_det'(Index0, List, Elem).
nth1(Index, List, Elem) :-
    var(Index), !,
    '$nth_gen'(List, Elem, 1, Index).
nth1(Index, _, _) :-
    throw(error(type_error(integer, Index), context(nth1/3, _))).

'$nth_det'(0, [Elem|_], Elem) :- !.
'$nth_det'(N, [_|Tail], Elem) :-
    N1 is N - 1,
    '$nth_det'(N1, Tail, Elem).

'$nth_gen'([Elem|_], Elem, Base, Base).
'$nth_gen'([_|Tail], Elem, N, Base) :-
    M is N + 1,
    '$nth_gen'(Tail, Elem, M, Base).

nth0(Index, List, Elem, Rest) :-
    integer(Index), !,
    Index >= 0,
    '$nth_del'(Index, List, Elem, Rest).
nth0(Index, List, Elem, Rest) :-
    var(Index),
    '$nth_gen_del'(List, Elem, Rest, 0, Index).

nth1(Index, List, Elem, Rest) :-
    integer(Index), !,
    Index0 is Index - 1,
    Index0 >= 0,
    '$nth_del'(Index0, List, Elem, Rest).
nth1(Index, List, Elem, Rest) :-
    var(Index),
    '$nth_gen_del'(List, Elem, Rest, 1, Index).

'$nth_del'(0, [Elem|Rest], Elem, Rest) :- !.
'$nth_del'(N, [H|T], Elem, [H|Rest]) :-
    N1 is N - 1,
    '$nth_del'(N1, T, Elem, Rest).

'$nth_gen_del'([Elem|Rest], Elem, Rest, Base, Base).
'$nth_gen_del'([H|T], Elem, [H|Rest], N, Base) :-
    M is N + 1,
    '$nth_gen_del'(T, Elem, Rest, M, Base).

permutation(Xs, Ys) :-
    '$skel_same_length'(Xs, Ys),
    '$perm'(Xs, Ys).

'$skel_same_length'(Xs, Ys) :-
    (   is_list(Xs) -> length(Xs, N), length(Ys, N)
    ;   is_list(Ys) -> length(Ys, N), length(Xs, N)
    ;   true
    ).

'$perm'([], []).
'$perm'(List, [First|Perm]) :-
    select(First, List, Rest),
    '$perm'(Rest, Perm).

predsort(P, L, Sorted) :-
    '$must_be_list'(L),
    '$must_be_partial_list'(Sorted),
    length(L, N),
    (   N =:= 0
    ->  Sorted = []
    ;   '$predsort'(P, N, L, _, Sorted1),
        Sorted = Sorted1
    ).

'$predsort'(P, 2, [X1,X2|L], L, R) :- !,
    call(P, Delta, X1, X2),
    '$sort2'(Delta, X1, X2, R).
'$predsort'(_, 1, [X|L], L, [X]) :- !.
'$predsort'(_, 0, L, L, []) :- !.
'$predsort'(P, N, L1, L3, R) :-
    N1 is N // 2,
    plus(N1, N2, N),
    '$predsort'(P, N1, L1, L2, R1),
    '$predsort'(P, N2, L2, L3, R2),
    '$predmerge'(P, R1, R2, R).

'$sort2'(<, X1, X2, [X1,X2]).
'$sort2'(=, X1, _,  [X1]).
'$sort2'(>, X1, X2, [X2,X1]).

'$predmerge'(_, [], R, R) :- !.
'$predmerge'(_, R, [], R) :- !.
'$predmerge'(P, [H1|T1], [H2|T2], Result) :-
    call(P, Delta, H1, H2), !,
    '$predmerge_'(Delta, P, H1, H2, T1, T2, Result).

'$predmerge_'(<, P, H1, H2, T1, T2, [H1|R]) :- '$predmerge'(P, T1, [H2|T2], R).
'$predmerge_'(=, P, H1, _, T1, T2, [H1|R])  :- '$predmerge'(P, T1, T2, R).
'$predmerge_'(>, P, H1, H2, T1, T2, [H2|R]) :- '$predmerge'(P, [H1|T1], T2, R).

'$must_be_list'(L) :-
    (   is_list(L) -> true
    ;   '$list_tail'(L, T), var(T) -> throw(error(instantiation_error, _))
    ;   throw(error(type_error(list, L), _))
    ).

'$must_be_partial_list'(L) :-
    '$list_tail'(L, T),
    (   var(T) -> true
    ;   T == [] -> true
    ;   throw(error(type_error(list, L), _))
    ).

'$list_tail'(L, T) :-
    (   var(L) -> T = L
    ;   L = [_|R] -> '$list_tail'(R, T)
    ;   T = L
    ).

% fail_if/1: the old name of \+/1 (kept for the INRIA suite and old programs).
fail_if(Goal) :-
    \+ Goal.
