% Golden input for the reader and writer: each clause is written back with writeq.
:- dynamic fact/2, counter/1.
:- op(700, xfx, ===>).
:- initialization(main).

fact(1, 'hello world').
fact(-1, - 1).
fact(0'a, "ab").
fact([a, b | T], T).
fact({x, y}, '{}'(z)).
rule(X) ===> goal(X).
append([], L, L).
append([H|T], L, [H|R]) :-
    append(T, L, R).
max(X, Y, Z) :- ( X >= Y -> Z = X ; Z = Y ).
neg(G) :- \+ G, !.
neg(_) :- \+ (a, b).
dcg --> [a], dcg, {write(x)}.
soft(X) :- ( member(X, [1,2]) *-> true ; fail ).
arith(X) :- X is 2 ** 3 + 4 * (5 - 6) / 7 mod 8 - -1.
ops(X) :- X = (a :- b), Y = [-], Z = f(-), W = - (1), V = -(-(1)), U = - (- a).
quoting('\n', '\\', 'it''s', [], '[]', {}, ';', ',', '|', 'Abc', é).
floats(1.0, 1.5e-7, 1.0e22, 123.456, -0.0).
big(123456789012345678901234567890, 0x1F, 0o17, 0b101, 0' ).
curly({a}).
strings(`back`, "double").
nested(f(g(h(i(j))))).
bar((a | b)).
