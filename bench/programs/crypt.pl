% crypt: the cryptarithmetic puzzle SEND + MORE = MONEY, by column-wise generate and test.
digit_sel(X, [X|T], T).
digit_sel(X, [H|T], [H|R]) :- digit_sel(X, T, R).

column(A, B, Cin, S, Cout) :-
    T is A + B + Cin,
    S is T mod 10,
    Cout is T // 10.

solve([S,E,N,D,M,O,R,Y]) :-
    Ds0 = [0,1,2,3,4,5,6,7,8,9],
    digit_sel(D, Ds0, Ds1), digit_sel(E, Ds1, Ds2),
    column(D, E, 0, Y0, C1), digit_sel(Y0, Ds2, Ds3), Y = Y0,
    digit_sel(N, Ds3, Ds4), digit_sel(R, Ds4, Ds5),
    column(N, R, C1, E0, C2), E0 =:= E,
    digit_sel(O, Ds5, Ds6),
    column(E, O, C2, N0, C3), N0 =:= N,
    digit_sel(S, Ds6, Ds7), S > 0, digit_sel(M, Ds7, _), M > 0,
    column(S, M, C3, O0, C4), O0 =:= O,
    C4 =:= M.

bench(N) :- between(1, N, _), solve(Sol), Sol == [9,5,6,7,1,0,8,2], fail.
bench(_).

bench_size(5, 1).
