"""Benchmarks of the iras logic engine: classic Prolog programs timed on the engine (and on SWI)."""
