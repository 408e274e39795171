"""Build the engine's compiled core: the modules of iras.logic.core.CORE through Cython.

The .py files stay the source (Cython's pure-Python mode, types in the .pxd files beside them).
Without Cython or a C compiler, or with IRAS_PURE=1, the install goes on with no extension
and the engine runs as pure Python (iras.logic.compiled() says which).
"""

import hashlib
import json
import os
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
LOGIC = HERE / "iras" / "logic"
# = iras.logic.core.CORE
CORE = ("terms", "database", "unify", "clausevm", "machine", "control", "compile",
        "builtins.termops", "builtins.typecheck", "builtins.arith", "builtins.order")


def source_hash(name):
    """As iras.logic.core.source_hash (setup.py runs before the package can be imported)."""
    h = hashlib.sha256()
    for suffix in (".py", ".pxd"):
        p = LOGIC / f"{name.replace('.', '/')}{suffix}"
        if p.exists():
            h.update(p.read_bytes())
        h.update(b"\0")
    return h.hexdigest()


class OptionalBuildExt(build_ext):
    """build_ext that leaves the pure-Python modules in use when compiling fails."""

    def finalize_options(self):
        super().finalize_options()
        if self.parallel is None:  # the modules compile side by side
            self.parallel = os.cpu_count() or 1

    def run(self):
        try:
            super().run()
        except Exception as e:  # noqa: BLE001 - no compiler: the fallback is the source
            print(f"iras: compiled core not built ({e}); the engine runs as pure Python",
                  file=sys.stderr)

    def build_extension(self, ext):
        try:
            super().build_extension(ext)
        except Exception as e:  # noqa: BLE001
            print(f"iras: {ext.name} not compiled ({e}); the engine runs as pure Python",
                  file=sys.stderr)


def ext_modules():
    if os.environ.get("IRAS_PURE"):
        return []
    try:
        from Cython.Build import cythonize
    except ImportError:
        print("iras: Cython not installed; the engine runs as pure Python", file=sys.stderr)
        return []
    (LOGIC / "core_stamp.json").write_text(
        json.dumps({n: source_hash(n) for n in CORE}, indent=1) + "\n")
    exts = cythonize([f"iras/logic/{n.replace('.', '/')}.py" for n in CORE], language_level=3,
                     quiet=True, build_dir="build/cython",
                     compiler_directives={"boundscheck": False})
    for ext in exts:
        ext.extra_compile_args = ["-g0"]  # no debug info: a smaller, quicker build
    return exts


setup(ext_modules=ext_modules(), cmdclass={"build_ext": OptionalBuildExt})
