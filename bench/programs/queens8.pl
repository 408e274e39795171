% queens8: all 92 solutions of the 8-queens problem (select-based generate and test).
queens(N, Qs) :- rng(1, N, Ns), queens(Ns, [], Qs).

queens([], Qs, Qs).
queens(Unplaced, Safe, Qs) :-
    sel(Q, Unplaced, Rest),
    \+ attack(Q, Safe),
    queens(Rest, [Q|Safe], Qs).

attack(X, Xs) :- attack(X, 1, Xs).
attack(X, N, [Y|_]) :- X =:= Y + N.
attack(X, N, [Y|_]) :- X =:= Y - N.
attack(X, N, [_|Ys]) :- N1 is N + 1, attack(X, N1, Ys).

sel(X, [X|T], T).
sel(X, [H|T], [H|R]) :- sel(X, T, R).

rng(N, N, [N]) :- !.
rng(I, N, [I|T]) :- I < N, I1 is I + 1, rng(I1, N, T).

all_queens(Count) :- findall(Q, queens(8, Q), L), length(L, Count).

bench(N) :- between(1, N, _), all_queens(92), fail.
bench(_).

bench_size(2, 1).
