"""The fiducial layout (kb/fiducials.toml) tells every stable class apart and fixes the yaw."""

import itertools

import numpy as np
import pytest

from iras.vision.models import class_models


def _mark_area(m):
    a, b, c = m.mark
    u, v = b - a, c - a
    return abs(u[0] * v[1] - u[1] * v[0]) / 2


def test_every_planar_top_face_has_one_mark(kb):
    for name, m in class_models(kb).items():
        if m.shape == "side":
            assert m.mark is None
        else:
            assert m.mark is not None, name


@pytest.mark.parametrize("pair", [("block_s1", "block_s2"), ("block_s3", "block_s4"),
                                  ("block_s5", "block_s6"), ("peg_up", "peg_down")])
def test_opposite_faces_differ_in_handedness_and_size(kb, pair):
    ms = class_models(kb)
    a, b = (ms[c] for c in pair)
    assert a.handed != 0 and b.handed != 0
    assert a.handed == -b.handed
    assert abs(_mark_area(a) - _mark_area(b)) > 0.25 * max(_mark_area(a), _mark_area(b))


def test_identical_outlines_only_within_pairs(kb):
    ms = class_models(kb)
    rects = {c: m for c, m in ms.items() if m.shape == "rect"}
    colour = {m.part: tuple(kb.part(m.part).color) for m in rects.values()}
    for (c1, m1), (c2, m2) in itertools.combinations(sorted(rects.items()), 2):
        if colour[m1.part] != colour[m2.part]:
            continue          # parts of another colour are told apart by it (segment.colour_labels)
        e1 = sorted(np.linalg.norm(np.roll(m1.outline, -1, 0) - m1.outline, axis=1))
        e2 = sorted(np.linalg.norm(np.roll(m2.outline, -1, 0) - m2.outline, axis=1))
        same = np.allclose(e1, e2)
        # same outline -> the marks must differ in handedness
        assert not same or m1.handed != m2.handed, (c1, c2)


def test_marks_lie_inside_their_faces_and_break_the_half_turn(kb):
    for name, m in class_models(kb).items():
        if m.shape == "rect":
            lo, hi = m.outline.min(axis=0), m.outline.max(axis=0)
            assert np.all(m.mark >= lo + 0.002) and np.all(m.mark <= hi - 0.002), name
            c = m.mark.mean(axis=0)
            assert np.linalg.norm(c - (-c)) > 0.02, name     # a half turn moves the mark far
        elif m.shape == "disc":
            assert np.all(np.linalg.norm(m.mark, axis=1) < m.radius - 0.001), name
