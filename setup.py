"""Build the engine's compiled core: the modules of iras.logic.core.CORE through Cython.

The .py files stay the source (Cython's pure-Python mode, types in the .pxd files beside them).
Without Cython or a C compiler, or with IRAS_PURE=1, the install goes on with no extension
and the engine runs as pure Python (iras.logic.compiled() says which).
"""

import importlib.util
import json
import os
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
LOGIC = HERE / "iras" / "logic"
def _core_sources():
    """iras/logic/core_sources.py, loaded by its path (the package cannot be imported yet)."""
    spec = importlib.util.spec_from_file_location("_iras_core_sources",
                                                  LOGIC / "core_sources.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_SOURCES = _core_sources()
CORE = _SOURCES.CORE


def source_hash(name):
    """iras.logic.core_sources.source_hash of a core module (its sources and every .pxd)."""
    return _SOURCES.source_hash(name, LOGIC)


STAMP = LOGIC / "core_stamp.json"
HASHES: dict = {}  # module -> source_hash as cythonize read the sources (ext_modules)


class OptionalBuildExt(build_ext):
    """build_ext that leaves the pure-Python modules in use when compiling fails.

    The stamp (iras.logic.core) is removed before the extensions build and written once
    every one of them has built: a module that fails to compile keeps its old extension
    file, and without the stamp that file is refused (stale build), never run."""

    def finalize_options(self):
        super().finalize_options()
        if self.parallel is None:  # the modules compile side by side
            self.parallel = os.cpu_count() or 1

    def run(self):
        self.failed = []
        if self.extensions:
            for path in self.stamp_paths():
                path.unlink(missing_ok=True)
        try:
            super().run()
        except Exception as e:  # noqa: BLE001 - no compiler: the fallback is the source
            print(f"iras: compiled core not built ({e}); the engine runs as pure Python",
                  file=sys.stderr)
            self.failed.append("build_ext")
        if self.extensions and not self.failed:
            self.write_stamp()

    def build_extension(self, ext):
        try:
            super().build_extension(ext)
        except Exception as e:  # noqa: BLE001
            print(f"iras: {ext.name} not compiled ({e}); the engine runs as pure Python",
                  file=sys.stderr)
            self.failed.append(ext.name)

    def stamp_paths(self) -> list:
        """The stamp beside the sources, and in build_lib when the build is not in place (the
        installed package's copy)."""
        if self.inplace:
            return [STAMP]
        return [STAMP, Path(self.build_lib) / "iras" / "logic" / STAMP.name]

    def write_stamp(self):
        names = [ext.name[len("iras.logic."):] for ext in self.extensions]
        text = json.dumps({n: HASHES.get(n) or source_hash(n) for n in names}, indent=1) + "\n"
        for path in self.stamp_paths():
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)


def ext_modules():
    if os.environ.get("IRAS_PURE"):
        return []
    try:
        from Cython.Build import cythonize
    except ImportError:
        print("iras: Cython not installed; the engine runs as pure Python", file=sys.stderr)
        return []
    HASHES.update({n: source_hash(n) for n in CORE})
    try:
        exts = cythonize([f"iras/logic/{n.replace('.', '/')}.py" for n in CORE],
                         language_level=3, quiet=True, build_dir="build/cython",
                         compiler_directives={"boundscheck": False})
    except Exception as e:  # noqa: BLE001 - a Cython error: no module of the core is used
        STAMP.unlink(missing_ok=True)
        print(f"iras: compiled core not built (Cython: {e}); the engine runs as pure Python",
              file=sys.stderr)
        return []
    for ext in exts:
        ext.extra_compile_args = ["-g0"]  # no debug info: a smaller, quicker build
    return exts


if __name__ == "__main__":  # as setuptools runs it (tests import the module)
    setup(ext_modules=ext_modules(), cmdclass={"build_ext": OptionalBuildExt})
