% apply.pl -- higher-order list predicates (after SWI-Prolog's library(apply)).

maplist(_, []).
maplist(G, [X|Xs]) :-
    call(G, X),
    maplist(G, Xs).

maplist(_, [], []).
maplist(G, [X|Xs], [Y|Ys]) :-
    call(G, X, Y),
    maplist(G, Xs, Ys).

maplist(_, [], [], []).
maplist(G, [X|Xs], [Y|Ys], [Z|Zs]) :-
    call(G, X, Y, Z),
    maplist(G, Xs, Ys, Zs).

maplist(_, [], [], [], []).
maplist(G, [X|Xs], [Y|Ys], [Z|Zs], [W|Ws]) :-
    call(G, X, Y, Z, W),
    maplist(G, Xs, Ys, Zs, Ws).

maplist(_, [], [], [], [], []).
maplist(G, [X|Xs], [Y|Ys], [Z|Zs], [W|Ws], [V|Vs]) :-
    call(G, X, Y, Z, W, V),
    maplist(G, Xs, Ys, Zs, Ws, Vs).

maplist(_, [], [], [], [], [], []).
maplist(G, [X|Xs], [Y|Ys], [Z|Zs], [W|Ws], [V|Vs], [U|Us]) :-
    call(G, X, Y, Z, W, V, U),
    maplist(G, Xs, Ys, Zs, Ws, Vs, Us).

foldl(G, List, V0, V) :-
    '$foldl1'(List, G, V0, V).

'$foldl1'([], _, V, V).
'$foldl1'([X|Xs], G, V0, V) :-
    call(G, X, V0, V1),
    '$foldl1'(Xs, G, V1, V).

foldl(G, List1, List2, V0, V) :-
    '$foldl2'(List1, List2, G, V0, V).

'$foldl2'([], [], _, V, V).
'$foldl2'([X|Xs], [Y|Ys], G, V0, V) :-
    call(G, X, Y, V0, V1),
    '$foldl2'(Xs, Ys, G, V1, V).

foldl(G, List1, List2, List3, V0, V) :-
    '$foldl3'(List1, List2, List3, G, V0, V).

'$foldl3'([], [], [], _, V, V).
'$foldl3'([X|Xs], [Y|Ys], [Z|Zs], G, V0, V) :-
    call(G, X, Y, Z, V0, V1),
    '$foldl3'(Xs, Ys, Zs, G, V1, V).

include(_, [], []).
include(P, [X|Xs], Included) :-
    (   call(P, X)
    ->  Included = [X|Included1]
    ;   Included = Included1
    ),
    include(P, Xs, Included1).

exclude(_, [], []).
exclude(P, [X|Xs], Included) :-
    (   call(P, X)
    ->  Included = Included1
    ;   Included = [X|Included1]
    ),
    exclude(P, Xs, Included1).

partition(_, [], [], []).
partition(P, [H|T], I, E) :-
    (   call(P, H)
    ->  I = [H|I1],
        E = E1
    ;   I = I1,
        E = [H|E1]
    ),
    partition(P, T, I1, E1).

partition(_, [], [], [], []).
partition(P, [H|T], L, E, G) :-
    call(P, Diff, H),
    '$partition5'(Diff, H, P, T, L, E, G).

'$partition5'(<, H, P, T, [H|L], E, G) :- !, partition(P, T, L, E, G).
'$partition5'(=, H, P, T, L, [H|E], G) :- !, partition(P, T, L, E, G).
'$partition5'(>, H, P, T, L, E, [H|G]) :- !, partition(P, T, L, E, G).
'$partition5'(Diff, _, _, _, _, _, _) :-
    throw(error(domain_error(order, Diff), context(partition/5, _))).

