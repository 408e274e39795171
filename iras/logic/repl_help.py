"""The toplevel's own predicates: listing/1 and help/1 (with the built-ins' modes).

    ?- help(atom_length).
    atom_length/2: atom_length(+Atom, -Length): the number of characters of Atom (built-in)

help/1 reads `engine.help_texts` (name/arity -> text, filled by whoever builds the session:
the cell's predicates) and MODES below (the built-ins most used, SWI's mode notation: + bound,
- unbound on entry, ? either, : a goal); another built-in shows its docstring's first line.
"""

from __future__ import annotations

from iras.logic.terms import Struct, deref
from iras.logic.writer import writeq_text

MODES_TEXT = """
atom_length(+Atom, -Length): the number of characters of Atom
atom_codes(?Atom, ?Codes): Atom as a list of character codes
atom_chars(?Atom, ?Chars): Atom as a list of one-character atoms
atom_concat(?A1, ?A2, ?A3): A3 is A1 followed by A2 (nondeterministic split)
sub_atom(+Atom, ?Before, ?Length, ?After, ?Sub): Sub is a part of Atom
atom_number(?Atom, ?Number): Atom is the text of Number
atom_string(?Atom, ?String): the same text as atom and string
atomic_list_concat(+List, -Atom): the concatenation of the atomic List
atomic_list_concat(?List, +Sep, ?Atom): join with Sep, or split Atom at Sep
number_codes(?Number, ?Codes): Number as character codes
char_code(?Char, ?Code): a one-character atom and its code
upcase_atom(+Atom, -Upper): Atom in upper case
downcase_atom(+Atom, -Lower): Atom in lower case
term_to_atom(?Term, ?Atom): Atom is the quoted text of Term, or Term read from Atom
split_string(+String, +SepChars, +PadChars, -SubStrings): split at any of SepChars
string_concat(?S1, ?S2, ?S3): S3 is S1 followed by S2
string_chars(?String, ?Chars): String as one-character atoms
string_codes(?String, ?Codes): String as character codes
string_length(+String, -Length): the number of characters
sub_string(+String, ?Before, ?Length, ?After, ?Sub): Sub is a part of String
number_string(?Number, ?String): String is the text of Number
length(?List, ?Length): List has Length elements (enumerates lists when both are unbound)
between(+Low, +High, ?X): Low =< X =< High, integers (High may be inf)
numlist(+Low, +High, -List): [Low, ..., High]
msort(+List, -Sorted): sorted in the standard order, duplicates kept
sort(+List, -Sorted): sorted in the standard order, duplicates removed
sort(+Key, +Order, +List, -Sorted): by argument Key (0: the whole term), Order @< @> @=< @>=
keysort(+Pairs, -Sorted): Key-Value pairs sorted by key, stable
reverse(?List, ?Reversed): the elements in reverse order
memberchk(?X, +List): X unifies with an element of List (once)
last(?List, ?Last): the last element
sum_list(+Numbers, -Sum): the sum of a list of numbers
max_list(+Numbers, -Max): the largest number
min_list(+Numbers, -Min): the smallest number
list_to_set(+List, -Set): duplicates (==) removed, first occurrences kept
flatten(+NestedList, -Flat): the non-list elements of a nested list
pairs_keys_values(?Pairs, ?Keys, ?Values): Pairs is Keys and Values zipped with -/2
is(-Value, +Expr): Value is the value of the arithmetic expression Expr
succ(?N, ?M): M is N + 1, both natural numbers
plus(?X, ?Y, ?Z): Z is X + Y (any two bound)
functor(?Term, ?Name, ?Arity): Term's name and arity, or a term of them
arg(?N, +Term, ?Arg): Arg is argument N of Term (enumerates N when unbound)
=..(?Term, ?List): Term as [Name|Args]
copy_term(+Term, -Copy): a copy with fresh variables (attributes copied)
term_variables(+Term, -Vars): the variables of Term, depth-first, left to right
compare(-Order, +T1, +T2): Order is <, = or > in the standard order
findall(+Template, :Goal, -Bag): every Template instance for which Goal succeeds
findall(+Template, :Goal, -Bag, ?Tail): the same, as a difference list
bagof(+Template, :Goal, -Bag): as findall, grouped by the free variables (fails if none)
setof(+Template, :Goal, -Set): as bagof, sorted without duplicates
forall(:Cond, :Action): Action succeeds for every solution of Cond
aggregate_all(+Spec, :Goal, -Result): count, sum(E), max(E), min(E), bag(E), set(E)
catch(:Goal, ?Catcher, :Recovery): run Goal; an exception unifying Catcher runs Recovery
throw(+Ball): raise Ball
once(:Goal): the first solution of Goal only
ignore(:Goal): Goal once, succeeding even if it fails
call(:Goal): run Goal (call/2..8 append arguments)
setup_call_cleanup(:Setup, :Goal, :Cleanup): Cleanup runs once when Goal is done
assert(+Clause): add Clause at the end of its predicate (as assertz/1)
asserta(+Clause): add Clause at the start of its predicate
assertz(+Clause): add Clause at the end of its predicate
retract(+Clause): remove the first clause unifying with Clause (nondeterministic)
retractall(+Head): remove every clause whose head unifies with Head
abolish(+Name/Arity): remove a dynamic predicate
clause(+Head, ?Body): Head :- Body is a clause of the program
dynamic(+PredSpecs): declare predicates dynamic
current_predicate(?Name/?Arity): a user predicate that is defined
predicate_property(?Head, ?Property): dynamic, static, built_in, defined, number_of_clauses(N)
current_op(?Priority, ?Type, ?Name): an operator definition
op(+Priority, +Type, +Names): define operators
current_prolog_flag(?Flag, ?Value): a flag's value
set_prolog_flag(+Flag, +Value): set a flag (double_quotes, stack_limit, ...)
nb_setval(+Key, +Value): a global value, kept on backtracking
nb_getval(+Key, -Value): a global value
statistics(+Key, -Value): runtime, cputime, walltime, inferences
consult(+File): load a Prolog file
write(+Term): write Term unquoted
print(+Term): write Term as writeq/1 does (portray hooks aside)
writeq(+Term): write Term quoted, so that it reads back
write_canonical(+Term): quoted, no operators, variables as _G
write_term(+Term, +Options): quoted(B), ignore_ops(B), max_depth(N), ...
portray_clause(+Clause): write Clause as listing/1 does, variables named A, B, ...
format(+Format, :Args): formatted output (~w ~q ~a ~d ~s ~p ~e ~f ~g ~n ~t~| ...)
format(+Output, +Format, :Args): the same to a stream, atom(A), string(S) or codes(C)
nl: a newline
read_term(-Term, +Options): read a term from the current input
dif(?A, ?B): A and B never become equal (a constraint)
freeze(?Var, :Goal): run Goal when Var is bound
halt: leave the toplevel
halt(+Status): leave with exit status Status
append(?L1, ?L2, ?L3): L3 is L1 followed by L2 (library)
append(+ListOfLists, ?List): the concatenation of the lists (library)
member(?X, ?List): X is an element of List (library)
select(?X, ?List, ?Rest): Rest is List without one X (library)
nth0(?N, ?List, ?X): X is element N of List, from 0 (library)
nth1(?N, ?List, ?X): X is element N of List, from 1 (library)
delete(+List, @X, -Rest): Rest is List without the elements unifying with X (library)
subtract(+Set, +Delete, -Rest): the elements of Set not in Delete (library)
permutation(?List, ?Perm): Perm is a permutation of List (library)
maplist(:Goal, ?List): Goal holds for every element (maplist/3..7: for parallel lists)
maplist(:Goal, ?L1, ?L2): Goal(X1, X2) for the elements of L1 and L2 in turn
foldl(:Goal, ?List, +V0, -V): fold Goal(X, V0, V1) over List (library)
include(:Goal, +List, -Included): the elements for which Goal succeeds (library)
exclude(:Goal, +List, -Excluded): the elements for which Goal fails (library)
listing(+Spec): the clauses of the predicates Name or Name/Arity
help(+Spec): this text for Name or Name/Arity
"""


# listing/1 in Prolog: every user predicate matching Name or Name/Arity, as SWI lists them
_LISTING = r"""
listing(Spec) :-
    ( Spec = N/A -> true ; N = Spec ),
    findall(N/A, ( current_predicate(N/A), functor(H, N, A),
                   \+ predicate_property(H, built_in) ), Ps0),
    sort(Ps0, Ps),
    ( Ps == [] -> format("% no predicate ~q~n", [Spec])
    ; forall(member(N1/A1, Ps), '$listing'(N1, A1)) ).
'$listing'(N, A) :-
    functor(H, N, A),
    ( predicate_property(H, dynamic) -> format(":- dynamic ~q.~n~n", [N/A]) ; true ),
    forall(clause(H, B), ( B == true -> portray_clause(H) ; portray_clause((H :- B)) )),
    nl.
"""


def install_toplevel(engine) -> None:
    """Add listing/1 and help/1 to an engine (the toplevel's own predicates)."""
    from iras.logic.reader import Reader

    for item in Reader().read_clauses(_LISTING, "<listing>"):
        engine.add_clause(item.term, library=True)
    if not hasattr(engine, "help_texts"):
        engine.help_texts = {}
    engine.register("help", 1, lambda spec: _help(engine, spec))


def modes() -> dict[tuple[str, int], str]:
    """name/arity -> 'mode line: meaning' from MODES_TEXT."""
    out = {}
    for line in MODES_TEXT.strip().splitlines():
        head = line.split(": ", 1)[0]
        name, _, args = head.partition("(")
        arity = len(args.rstrip(")").split(",")) if args else 0
        out[(name, arity)] = line
    return out


def help_entries(engine, spec) -> list[str]:
    """The help texts for Name or Name/Arity: the session's (help_texts), a built-in's mode
    line (MODES_TEXT), else a built-in's docstring (its first line)."""
    from iras.logic.builtins.registry import DET, NONDET

    spec = deref(spec)
    if type(spec) is Struct and spec.name == "/" and len(spec.args) == 2:
        name, arity = deref(spec.args[0]), deref(spec.args[1])
    else:
        name, arity = spec, None

    def wanted(key) -> bool:
        return key[0] == name and (arity is None or key[1] == arity)

    texts = {k: v for k, v in getattr(engine, "help_texts", {}).items() if wanted(k)}
    for k, line in modes().items():
        if wanted(k) and k not in texts:
            texts[k] = f"{line} (built-in)"
    for table in (DET, NONDET):
        for k in table:
            if wanted(k) and k not in texts:
                doc = (table[k].__doc__ or "").strip().splitlines()
                texts[k] = "built-in" + (f": {doc[0]}" if doc else "")
    return [f"{k[0]}/{k[1]}: {texts[k]}" for k in sorted(texts)]


def _help(engine, spec) -> bool:
    lines = help_entries(engine, spec)
    if not lines:
        lines = [f"no help for {writeq_text(spec)} (try help(Name) or help(Name/Arity))"]
    engine.output.write("\n".join(lines) + "\n")
    return True


