% tak: the Takeuchi function, tak(18, 12, 6) (63,609 calls; heavy on arithmetic).
tak(X, Y, Z, A) :-
    X =< Y, !,
    Z = A.
tak(X, Y, Z, A) :-
    X1 is X - 1, Y1 is Y - 1, Z1 is Z - 1,
    tak(X1, Y, Z, A1),
    tak(Y1, Z, X, A2),
    tak(Z1, X, Y, A3),
    tak(A1, A2, A3, A).

bench(N) :- between(1, N, _), tak(18, 12, 6, 7), fail.
bench(_).

bench_size(1, 1).
