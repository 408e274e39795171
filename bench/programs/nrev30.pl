% nrev30: naive reverse of a 30-element list (496 logical inferences per reversal).
app([], L, L).
app([H|T], L, [H|R]) :- app(T, L, R).

nrev([], []).
nrev([H|T], R) :- nrev(T, RT), app(RT, [H], R).

range(N, N, [N]) :- !.
range(I, N, [I|T]) :- I < N, I1 is I + 1, range(I1, N, T).

bench(N) :- range(1, 30, L), between(1, N, _), nrev(L, _), fail.
bench(_).

% iterations: full quick
bench_size(2000, 200).
