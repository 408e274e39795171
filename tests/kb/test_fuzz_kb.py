"""Fuzz the kb loader: mutated values, shapes and bytes of a copy of kb/ (a seeded loop).

Whatever the mutation, load_kb either loads or raises a KbError naming a kb file (the mutated
one, or the other side of a cross-file check) and its line when it has one; no other exception
escapes.
"""

import random
import re
import shutil

import pytest

from iras.errors import KbError
from iras.kb.loader import KB_FILES, default_root, load_kb

ROUNDS = 400

VALUES = ['"abc"', "0", "-1", "0.0", "-0.5", "1e400", "nan", "inf", "-inf", "true", "[]",
          "[1]", "[1, 2, 3, 4, 5, 6, 7]", '["a", "b"]', "{}", "{a = 1}", "[[1, 2], [3]]",
          '"f9"', "1" + "0" * 400, "[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0, 0.0]", '[["x", "y"]]',
          '[["seat", "f6"], ["seat", "f6"], ["seat", "f6"]]', "[nan, 1.0, 2.0]", "2.0"]
ASSIGN = re.compile(r"^(\s*[A-Za-z0-9_+\-]+\s*=\s*)(.+)$")


def _mutate(rng: random.Random, text: str) -> str:
    lines = text.splitlines(keepends=True)
    assigns = [i for i, ln in enumerate(lines) if ASSIGN.match(ln)]
    headers = [i for i, ln in enumerate(lines) if ln.lstrip().startswith("[")]
    kind = rng.choice(["value", "value", "value", "value", "drop", "dup", "header", "drop_header",
                       "truncate", "bytes", "swap"])
    if kind in ("value", "drop", "dup", "swap") and assigns:
        i = rng.choice(assigns)
        m = ASSIGN.match(lines[i])
        if kind == "value":
            lines[i] = m.group(1) + rng.choice(VALUES) + "\n"
        elif kind == "drop":
            del lines[i]
        elif kind == "dup":
            lines.insert(i, lines[i])
        else:
            j = rng.choice(assigns)
            lines[i] = m.group(1) + ASSIGN.match(lines[j]).group(2).rstrip("\n") + "\n"
        return "".join(lines)
    if kind in ("header", "drop_header") and headers:
        i = rng.choice(headers)
        if kind == "header":
            lines[i] = lines[i].replace("]", "x]", 1)
        else:
            del lines[i]
        return "".join(lines)
    if kind == "truncate":
        return text[: rng.randrange(len(text))]
    at = rng.randrange(len(text))
    junk = rng.choice(["\x00", "[[", "]", "= =", '"', "\\", "\ufffd", "#\n[a.b]\nc = 1\n"])
    return text[:at] + junk + text[at:]


def test_the_kb_loader_never_lets_a_raw_exception_out(tmp_path):
    src = default_root()
    originals = {name: (src / name).read_bytes() for name in KB_FILES}
    dst = tmp_path / "kb"
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("regrasp", "vision"))
    rng = random.Random(17)
    outcomes = {"loaded": 0, "refused": 0}
    for rnd in range(ROUNDS):
        name = rng.choice(KB_FILES)
        text = originals[name].decode("utf-8")
        mutated = _mutate(rng, text)
        data = mutated.encode("utf-8")
        if rng.random() < 0.05:                            # a byte that is not UTF-8
            at = rng.randrange(len(data) + 1)
            data = data[:at] + b"\xff" + data[at:]
        (dst / name).write_bytes(data)
        try:
            load_kb(dst)
            outcomes["loaded"] += 1
        except KbError as err:
            outcomes["refused"] += 1
            # the mutated file, or the other file of a cross-file check (a fiducial's part)
            where = err.path
            assert where in {str(dst / n) for n in KB_FILES}, (rnd, name, str(err))
            assert str(err).startswith(where), (rnd, name, str(err))
            if err.line is not None:
                assert str(err).startswith(f"{where}:{err.line}:"), (rnd, str(err))
        except Exception as exc:  # noqa: BLE001 - the failure this test looks for
            pytest.fail(f"round {rnd}: {name}: {type(exc).__name__}: {exc}")
        finally:
            (dst / name).write_bytes(originals[name])
    # the loop exercised both outcomes, mostly refusals
    assert outcomes["refused"] > ROUNDS // 2 and outcomes["loaded"] > 10, outcomes
