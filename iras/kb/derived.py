"""kb/derived/<part>.json: what `iras kb build` derived from one part's description.

Each file carries the digest of the description it was derived from (the part's [parts.NAME]
table as parsed, and its fiducial rows: comments and layout do not count). The loader reads a
part's stable pose classes from it when parts.toml names none; a file whose digest is not the
description's is stale, and loading it is an error that says to run `iras kb build`.

What the data is:
  derived = {"part", "digest", "version", "content_digest", "stable_poses": {class: face},
             "candidates": [...], "drops": {...}, "grasps": {...}, "placements": [...],
             "bodies": {...}, "silhouettes": {...}}   (only part, digest and stable_poses are
             read back at run time; the rest is the build's record, shown by `iras kb show`)
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from iras.errors import KbError
from iras.kb.files import JsonFile, content_digest, write_atomic

DERIVED_VERSION = 1
FOLDER = "derived"


class DerivedFileError(KbError):
    """A kb/derived file is missing, stale, damaged or edited."""


def description_digest(table: Any, fiducials: list[Any]) -> str:
    """Return the digest of a part's description: its parsed TOML table and fiducial rows."""
    return content_digest({"part": table, "fiducials": fiducials})[:16]


def path_of(root: str | Path, part: str) -> Path:
    """Return kb/derived/<part>.json under kb folder `root`."""
    return Path(root) / FOLDER / f"{part}.json"


def write(root: str | Path, part: str, digest: str, body: dict[str, Any]) -> Path:
    """Store the derived record of `part` (atomically, with its content digest)."""
    data = {"part": part, "digest": digest, "version": DERIVED_VERSION, **body}
    text = json.dumps({"content_digest": content_digest(data), **data}, indent=1)
    path = path_of(root, part)
    write_atomic(path, text + "\n")
    return path


def read(root: str | Path, part: str, digest: str | None = None) -> dict[str, Any]:
    """Return the derived record of `part`; refuse it if damaged, edited or (with `digest`)
    derived from another description."""
    path = path_of(root, part)
    if not path.is_file():
        raise DerivedFileError(f"no derived data for part '{part}' (run 'iras kb build')",
                               path=str(path))
    f = JsonFile(path, DerivedFileError)
    d = f.table(f.read(), "", ("part", "digest", "version", "content_digest", "stable_poses"))
    f.digest({k: v for k, v in d.items() if k != "content_digest"}, d["content_digest"])
    if d["part"] != part:
        f.fail("part", f"is {d['part']!r}, expected {part!r}")
    if d["version"] != DERIVED_VERSION:
        f.fail("version", f"is {d['version']!r}, expected {DERIVED_VERSION} "
                          f"(run 'iras kb build')")
    if digest is not None and d["digest"] != digest:
        f.fail("digest", f"stale: parts.{part} changed since it was built (run 'iras kb build')")
    poses = f.table(d["stable_poses"], "stable_poses")
    for cls, face in poses.items():
        f.text(face, f"stable_poses.{cls}")
    return d


def is_current(root: str | Path, part: str, digest: str) -> bool:
    """Return True when kb/derived/<part>.json is whole and derived from this description."""
    try:
        read(root, part, digest)
    except DerivedFileError:
        return False
    return True
