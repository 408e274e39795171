% generated: 17 November 1989
% option(s): SOURCE_TRANSFORM_1
%
%   tak
%
%   Evan Tick (from Lisp version by R. P. Gabriel)
%
%   (almost) Takeuchi function (recursive arithmetic)

top:-tak.

tak :- tak(18,12,6,_).

tak(X,Y,Z,A) :-
        X =< Y,
        Z = A.
tak(X,Y,Z,A) :-
	X > Y,
        X1 is X - 1,
        tak(X1,Y,Z,A1),
        Y1 is Y - 1,
        tak(Y1,Z,X,A2),
        Z1 is Z - 1,
        tak(Z1,X,Y,A3),
        tak(A1,A2,A3,A).

% ---------------------------------------------------------------------------
% iras bench harness (added; not part of the original program).
% bench(N) runs top/0 N times as SWI-Prolog's bench/run.pl does (first solution,
% bindings undone) and fails if top/0 fails; bench_answer/1 is the program's
% answer, checked by bench/runner.py against bench_digest/1 (SHA-256 prefix of
% its writeq text, as SWI-Prolog 9.0.4 computes it).
bench(N) :- between(1, N, _), \+ top, !, fail.
bench(_).
bench_answer(A) :- tak(18, 12, 6, A).
bench_size(6, 1).
bench_digest('7902699be42c8a8e').
