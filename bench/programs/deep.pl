% deep: a non-tail recursion N levels deep (len/2 over an N-element list).
len([], 0).
len([_|T], N) :- len(T, N0), N is N0 + 1.

bench(N) :- length(L, N), len(L, M), M =:= N.

bench_size(1000000, 100000).
