"""PDDL in and out (iras pddl import/export, iras plan --pddl): see iras.pddl.api."""
