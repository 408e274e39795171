"""Derived kb files (kb/regrasp, kb/vision) and caches: atomic writes, content digests, and
shape checks of JSON read back, each failure one line naming the file and the key.

What the data is:
  digest = sha256 hex of a JSON value's canonical text (sorted keys, no spaces)
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any, NoReturn

from iras.errors import IrasError


def canonical_json(data: object) -> str:
    """The one text a JSON value digests as (sorted keys, no spaces)."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def content_digest(data: object) -> str:
    return hashlib.sha256(canonical_json(data).encode()).hexdigest()


def write_atomic(path: Path, text: str) -> None:
    """Write `text` to `path` through a unique temporary file and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


class JsonFile:
    """A JSON file read back and checked key by key; `error` is the IrasError class raised."""

    def __init__(self, path: str | Path, error: type[IrasError] = IrasError):
        self.path = Path(path)
        self.error = error

    def fail(self, key: str, message: str) -> NoReturn:
        where = f"{key}: " if key else ""
        raise self.error(f"{where}{message}", path=str(self.path))

    def read(self) -> Any:
        """Return the parsed JSON, or raise (unreadable, not UTF-8, not JSON: half-written)."""
        try:
            raw = self.path.read_bytes()
        except FileNotFoundError:
            self.fail("", "no such file")
        except OSError as exc:
            self.fail("", f"cannot read: {exc.strerror or exc}")
        try:
            return json.loads(raw.decode("utf-8"))
        except UnicodeDecodeError:
            self.fail("", "not UTF-8 text")
        except (ValueError, RecursionError) as exc:
            self.fail("", f"not JSON ({type(exc).__name__}: truncated or damaged)")

    # -- shape checks: each returns the value, or raises naming the key ---------------------
    def table(self, value: Any, key: str, keys: tuple[str, ...] = ()) -> dict:
        if not isinstance(value, dict):
            self.fail(key, f"expected an object, got {_kind(value)}")
        for k in keys:
            if k not in value:
                self.fail(f"{key}.{k}" if key else k, "missing key")
        return value

    def seq(self, value: Any, key: str, n: int | None = None) -> list:
        if not isinstance(value, list) or (n is not None and len(value) != n):
            what = f"a list of {n}" if n is not None else "a list"
            self.fail(key, f"expected {what}, got {_kind(value)}")
        return value

    def text(self, value: Any, key: str) -> str:
        if not isinstance(value, str):
            self.fail(key, f"expected a string, got {_kind(value)}")
        return value

    def integer(self, value: Any, key: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(key, f"expected an integer, got {_kind(value)}")
        return value

    def number(self, value: Any, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                not math.isfinite(float(value)):
            self.fail(key, f"expected a finite number, got {_kind(value)}")
        return float(value)

    def numbers(self, value: Any, key: str, n: int | None = None) -> list[float]:
        return [self.number(x, f"{key}[{i}]") for i, x in enumerate(self.seq(value, key, n))]

    def matrix(self, value: Any, key: str, rows: int | None, cols: int | None
               ) -> list[list[float]]:
        """A list of `rows` lists of `cols` finite numbers (None: any count)."""
        return [self.numbers(r, f"{key}[{i}]", cols)
                for i, r in enumerate(self.seq(value, key, rows))]

    def digest(self, data: Any, stored: Any, key: str = "content_digest") -> None:
        """Refuse the file unless `stored` is the digest of `data`."""
        if stored != content_digest(data):
            self.fail(key, "does not match the content (edited or damaged)")


def _kind(value: Any) -> str:
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return repr(value)[:40]
