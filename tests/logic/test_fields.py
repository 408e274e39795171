"""iras.logic.fields: the compiled types' object fields read and write as slots."""

import pytest

from iras.logic import compiled, fields
from iras.logic.database import Clause, Pred
from iras.logic.terms import Struct, Var


@pytest.mark.parametrize("cls, name", [(Var, "ref"), (Var, "attrs"), (Var, "serial"),
                                       (Struct, "name"), (Struct, "args"), (Pred, "idx"),
                                       (Pred, "clauses"), (Clause, "fn")])
def test_object_fields_are_member_descriptors(cls, name):
    assert type(cls.__dict__[name]).__name__ == "member_descriptor"


def test_values_round_trip_through_python_and_the_core():
    from iras.logic.terms import deref

    v, w = Var(), Var()
    s = Struct("f", (v, 2))
    v.ref = w
    w.ref = 7
    assert deref(v) == 7  # the core reads what Python wrote
    assert s.name == "f" and s.args[1] == 2 and v.attrs is None
    p = Pred("p", 2)
    assert p.name == "p" and p.arity == 2 and p.kind == 0 and p.allcl == ()


def test_install_again_changes_nothing():
    assert fields.install() == []


@pytest.mark.skipif(not compiled(), reason="a C int field only in the compiled core")
def test_c_number_fields_stay():
    p = Pred("p", 1)
    p.kind = 3
    assert p.kind == 3
    with pytest.raises(TypeError):
        p.kind = "x"
