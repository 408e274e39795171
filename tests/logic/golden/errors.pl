ok(1).
bad(1 2).
ok(2).
unbalanced(a)).
ok(3).
open(list, [a, b.
ok(4).
quote('unterminated).
ok(5).
clash :- a = b = c.
ok(6).
trailing
