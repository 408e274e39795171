% yall.pl -- lambda expressions (after SWI-Prolog's library(yall)).
%
%   Params>>Body     called with call/N: a copy of Params>>Body (fresh variables, attributes
%                    not copied) is taken, Params are unified with the first arguments, and
%                    the remaining arguments are appended to Body.
%   Free/Lambda      variables of Free are global: shared with the context, not copied.
%   \X^Body          lambda abstraction: X is local, bound to the argument.

'>>'(Ps, B) :- '$yall'(Ps, B, []).
'>>'(Ps, B, A1) :- '$yall'(Ps, B, [A1]).
'>>'(Ps, B, A1, A2) :- '$yall'(Ps, B, [A1,A2]).
'>>'(Ps, B, A1, A2, A3) :- '$yall'(Ps, B, [A1,A2,A3]).
'>>'(Ps, B, A1, A2, A3, A4) :- '$yall'(Ps, B, [A1,A2,A3,A4]).
'>>'(Ps, B, A1, A2, A3, A4, A5) :- '$yall'(Ps, B, [A1,A2,A3,A4,A5]).
'>>'(Ps, B, A1, A2, A3, A4, A5, A6) :- '$yall'(Ps, B, [A1,A2,A3,A4,A5,A6]).
'>>'(Ps, B, A1, A2, A3, A4, A5, A6, A7) :- '$yall'(Ps, B, [A1,A2,A3,A4,A5,A6,A7]).

'$yall'(Ps0, B0, Args) :-
    (   nonvar(Ps0), Ps0 = Free/Ps1
    ->  copy_term_nat(Free/Ps1-B0, Free1/Ps-B),
        Free1 = Free
    ;   copy_term_nat(Ps0-B0, Ps-B)
    ),
    '$yall_bind'(Ps, Args, Rest),
    '$yall_call'(B, Rest).

'$yall_bind'([], Rest, Rest) :- !.
'$yall_bind'([P|Ps], [A|As], Rest) :- !,
    P = A,
    '$yall_bind'(Ps, As, Rest).
'$yall_bind'(_, [], []).

'$yall_call'(B, []) :- !, call(B).
'$yall_call'(B, [A1]) :- !, call(B, A1).
'$yall_call'(B, [A1,A2]) :- !, call(B, A1, A2).
'$yall_call'(B, [A1,A2,A3]) :- !, call(B, A1, A2, A3).
'$yall_call'(B, [A1,A2,A3,A4]) :- !, call(B, A1, A2, A3, A4).
'$yall_call'(B, [A1,A2,A3,A4,A5]) :- !, call(B, A1, A2, A3, A4, A5).
'$yall_call'(B, [A1,A2,A3,A4,A5,A6]) :- call(B, A1, A2, A3, A4, A5, A6).

'/'(Free, L) :- '$yall_slash'(Free, L, []).
'/'(Free, L, A1) :- '$yall_slash'(Free, L, [A1]).
'/'(Free, L, A1, A2) :- '$yall_slash'(Free, L, [A1,A2]).
'/'(Free, L, A1, A2, A3) :- '$yall_slash'(Free, L, [A1,A2,A3]).
'/'(Free, L, A1, A2, A3, A4) :- '$yall_slash'(Free, L, [A1,A2,A3,A4]).
'/'(Free, L, A1, A2, A3, A4, A5) :- '$yall_slash'(Free, L, [A1,A2,A3,A4,A5]).

'$yall_slash'(Free, L0, Args) :-
    copy_term_nat(Free/L0, Free1/L),
    Free1 = Free,
    '$yall_lambda'(L, Args).

'\\'(L) :- '$yall_backslash'(L, []).
'\\'(L, A1) :- '$yall_backslash'(L, [A1]).
'\\'(L, A1, A2) :- '$yall_backslash'(L, [A1,A2]).
'\\'(L, A1, A2, A3) :- '$yall_backslash'(L, [A1,A2,A3]).
'\\'(L, A1, A2, A3, A4) :- '$yall_backslash'(L, [A1,A2,A3,A4]).
'\\'(L, A1, A2, A3, A4, A5) :- '$yall_backslash'(L, [A1,A2,A3,A4,A5]).

'$yall_backslash'(L0, Args) :-
    copy_term_nat(L0, L),
    '$yall_lambda'(\L, Args).

% '$yall_lambda'(+Lambda, +Args): Lambda is already a private copy (nothing is copied here).
'$yall_lambda'(\X^B, [A|As]) :- !,
    X = A,
    '$yall_hat'(B, As).
'$yall_lambda'(\B, As) :- !,
    '$yall_call'(B, As).
'$yall_lambda'(Ps>>B, As) :- !,
    '$yall_bind'(Ps, As, Rest),
    '$yall_call'(B, Rest).
'$yall_lambda'(G, As) :-
    '$yall_call'(G, As).

'$yall_hat'(X^B, [A|As]) :- !,
    X = A,
    '$yall_hat'(B, As).
'$yall_hat'(\L, As) :- !,
    '$yall_lambda'(\L, As).
'$yall_hat'(B, As) :-
    '$yall_call'(B, As).
