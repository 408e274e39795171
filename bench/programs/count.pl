% count: a tail-recursive count loop of N steps (constant memory under last-call optimisation).
count(N, N) :- !.
count(I, N) :- I1 is I + 1, count(I1, N).

bench(N) :- count(0, N).

bench_size(1000000, 100000).
