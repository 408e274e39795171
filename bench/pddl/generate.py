"""Write the PDDL benchmark files of bench/planning.py --section pddl (seeded, reproducible).

    python bench/pddl/generate.py        # rewrites bench/pddl/{blocksworld,gripper,chain}/

blocksworld  4 operators, typed; n = 4..10 blocks, random towers to random towers (seed n)
gripper      the IPC-1998 domain (untyped, type predicates); n = 2..10 balls from rooma to roomb
chain        the chain assembly of rules/examples/assembly/ in PDDL (STRIPS + typing, which
             pyperplan reads): part 1 fixtured, part i+1 mated into part i
"""

from __future__ import annotations

import itertools
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent

BLOCKS = """\
(define (domain blocksworld)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block)
               (handempty) (holding ?x - block))
  (:action pick-up
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down
    :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty))
                 (not (on ?x ?y)))))
"""

GRIPPER = """\
(define (domain gripper-strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g)
               (carry ?o ?g))
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room)
                       (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper)
                       (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""

CHAIN = """\
(define (domain chain-assembly)
  (:requirements :strips :typing)
  (:types part fixture)
  (:predicates (on-table ?p - part) (located ?p - part) (holding ?p - part) (handempty)
               (available ?f - fixture) (fixtured ?p - part ?f - fixture) (mounted ?p - part)
               (mated ?p - part ?q - part))
  (:action locate
    :parameters (?p - part)
    :precondition (on-table ?p)
    :effect (located ?p))
  (:action pickup
    :parameters (?p - part)
    :precondition (and (located ?p) (on-table ?p) (handempty))
    :effect (and (holding ?p) (not (on-table ?p)) (not (located ?p)) (not (handempty))))
  (:action fixture
    :parameters (?p - part ?f - fixture)
    :precondition (and (holding ?p) (available ?f))
    :effect (and (fixtured ?p ?f) (mounted ?p) (handempty) (not (holding ?p))
                 (not (available ?f))))
  (:action assemble
    :parameters (?p - part ?q - part)
    :precondition (and (mounted ?q) (holding ?p))
    :effect (and (mated ?p ?q) (mounted ?p) (handempty) (not (holding ?p)))))
"""


def towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    order = blocks[:]
    rng.shuffle(order)
    out: list[list[str]] = []
    for b in order:
        if out and rng.random() < 0.6:
            out[rng.randrange(len(out))].append(b)
        else:
            out.append([b])
    return out


def state(ts: list[list[str]]) -> list[str]:
    facts = []
    for t in ts:
        facts.append(f"(ontable {t[0]})")
        facts += [f"(on {b} {a})" for a, b in itertools.pairwise(t)]
        facts.append(f"(clear {t[-1]})")
    return facts


def blocks_problem(n: int) -> str:
    rng = random.Random(n)
    names = [f"b{i}" for i in range(1, n + 1)]
    init = state(towers(names, rng)) + ["(handempty)"]
    goal = [f for f in state(towers(names, rng)) if f.startswith("(on ")]
    return (f"(define (problem bw-{n}) (:domain blocksworld)\n  (:objects {' '.join(names)}"
            f" - block)\n  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")


def gripper_problem(n: int) -> str:
    balls = [f"ball{i}" for i in range(1, n + 1)]
    init = ["(room rooma)", "(room roomb)", "(gripper left)", "(gripper right)",
            "(at-robby rooma)", "(free left)", "(free right)"]
    init += [f"(ball {b})" for b in balls] + [f"(at {b} rooma)" for b in balls]
    goal = [f"(at {b} roomb)" for b in balls]
    return (f"(define (problem gripper-{n}) (:domain gripper-strips)\n"
            f"  (:objects rooma roomb left right {' '.join(balls)})\n"
            f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")


def chain_problem(n: int) -> str:
    parts = [f"p{i}" for i in range(1, n + 1)]
    init = [f"(on-table {p})" for p in parts] + ["(handempty)", "(available jig)"]
    goal = ["(fixtured p1 jig)"] + [f"(mated {parts[i + 1]} {parts[i]})" for i in range(n - 1)]
    return (f"(define (problem chain-{n}) (:domain chain-assembly)\n"
            f"  (:objects {' '.join(parts)} - part jig - fixture)\n"
            f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")


FAMILIES = {
    "blocksworld": (BLOCKS, blocks_problem, range(4, 11)),
    "gripper": (GRIPPER, gripper_problem, range(2, 11)),
    "chain": (CHAIN, chain_problem, range(2, 11)),
}


def main() -> None:
    for fam, (domain, make, sizes) in FAMILIES.items():
        d = HERE / fam
        d.mkdir(exist_ok=True)
        (d / "domain.pddl").write_text(domain, encoding="utf-8")
        for n in sizes:
            (d / f"p{n:02d}.pddl").write_text(make(n), encoding="utf-8")


if __name__ == "__main__":
    main()
