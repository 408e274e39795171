% builtins.pl -- mode dispatch for built-ins that are usually deterministic.
% The deterministic modes run a @det Python built-in, so no choicepoint is left behind;
% only the enumerating modes use the @nondet (generator) version.

arg(N, T, A) :-
    integer(N), !,
    '$arg'(N, T, A).
arg(N, T, A) :-
    var(N), !,
    '$arg_enum'(N, T, A).
arg(N, T, A) :-
    '$arg'(N, T, A).

length(L, N) :-
    '$length_mode_det'(L, N), !,
    '$length'(L, N).
length(L, N) :-
    '$length_enum'(L, N).

atom_concat(A, B, C) :-
    '$concat_mode_det'(A, B, C), !,
    '$atom_concat'(A, B, C).
atom_concat(A, B, C) :-
    '$atom_concat_enum'(A, B, C).
