% generated: 25 October 1989
% option(s):
%
%   (deriv) ops8
%
%   David H. D. Warren
%   Copyright: Public domain
%
%   symbolic derivative of (x+1)*((^(x,2)+2)*(^(x,3)+3))

top:-ops8,log10,divide10.

ops8 :- d((x+1)*((^(x,2)+2)*(^(x,3)+3)),x,_).
log10 :- d(log(log(log(log(log(log(log(log(log(log(x)))))))))),x,_).
divide10 :- d(((((((((x/x)/x)/x)/x)/x)/x)/x)/x)/x,x,_).

d(U+V,X,DU+DV) :- !,
    d(U,X,DU),
    d(V,X,DV).
d(U-V,X,DU-DV) :- !,
    d(U,X,DU),
    d(V,X,DV).
d(U*V,X,DU*V+U*DV) :- !,
    d(U,X,DU),
    d(V,X,DV).
d(U/V,X,(DU*V-U*DV)/(^(V,2))) :- !,
    d(U,X,DU),
    d(V,X,DV).
d(^(U,N),X,DU*N*(^(U,N1))) :- !,
    integer(N),
    N1 is N-1,
    d(U,X,DU).
d(-U,X,-DU) :- !,
    d(U,X,DU).
d(exp(U),X,exp(U)*DU) :- !,
    d(U,X,DU).
d(log(U),X,DU/U) :- !,
    d(U,X,DU).
d(X,X,1) :- !.
d(_,_,0).

% ---------------------------------------------------------------------------
% iras bench harness (added; not part of the original program).
% bench(N) runs top/0 N times as SWI-Prolog's bench/run.pl does (first solution,
% bindings undone) and fails if top/0 fails; bench_answer/1 is the program's
% answer, checked by bench/runner.py against bench_digest/1 (SHA-256 prefix of
% its writeq text, as SWI-Prolog 9.0.4 computes it).
bench(N) :- between(1, N, _), \+ top, !, fail.
bench(_).
bench_answer(A) :- findall(D, (member(E, [(x+1)*((^(x,2)+2)*(^(x,3)+3)), log(log(log(log(log(log(log(log(log(log(x)))))))))), ((((((((x/x)/x)/x)/x)/x)/x)/x)/x)/x]), d(E, x, D)), A).
bench_size(13977, 1398).
bench_digest('d06dca559595522f').
