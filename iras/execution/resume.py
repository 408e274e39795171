"""What a demo report was made with, so that a batch can resume: digests, settings, atomic files.

Each report carries its provenance: the digests of the code (iras/**/*.py), of the rule folder
and of the kb, and the run's settings (goal, rules folder, fault, pictures). `iras batch --out DIR`
keeps a seed's report only when it is complete and its provenance equals the current one; a
folder whose reports or summary were made with other settings is refused (unless --force).

What the data is:
  Provenance = dict    # {"code": hex, "rules": hex, "kb": hex, "settings": Settings}
  Settings   = dict    # {"goal": str, "rules": str (absolute folder), "fault": str | None,
                       #  "pictures": bool}
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

_CODE: list[str] = []          # this process's code digest, computed once


def code_digest() -> str:
    """Return a hash of the iras package's Python sources (the code a report was made with)."""
    if not _CODE:
        pkg = Path(__file__).resolve().parents[1]
        h = hashlib.sha256()
        for p in sorted(pkg.rglob("*.py")):
            h.update(p.relative_to(pkg).as_posix().encode())
            h.update(p.read_bytes())
        _CODE.append(h.hexdigest()[:16])
    return _CODE[0]


def rules_folder(rules: str | Path | None) -> Path:
    """Return the rule folder a run uses: `rules`, or the shipped rules/."""
    from iras.dsl.loader import default_rules_dir

    return Path(rules).resolve() if rules is not None else default_rules_dir().resolve()


def rules_digest(rules: str | Path | None) -> str:
    """Return a hash of the .rules files of the folder (names and bytes)."""
    from iras.dsl.loader import rule_files

    h = hashlib.sha256()
    for p in rule_files(rules_folder(rules)):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def settings(goal: str, rules: str | Path | None, fault: str | None,
             pictures: bool, obstacles: int = 0, touching: bool = False,
             uncertainty: str = "on", planner: str = "rrtconnect",
             sensing: str | None = None) -> dict[str, Any]:
    """Return the settings record of a run; each other experiment is named only when it is
    not the default (random obstacles, --touching throws, remedies off, another arm planner,
    sensors that are not ideal: `sensing` a level of kb/sensing.toml, None its default)."""
    from iras.kb import sensing as sensing_kb

    out = {"goal": goal, "rules": str(rules_folder(rules)), "fault": fault,
           "pictures": bool(pictures)}
    if obstacles:
        out["obstacles"] = int(obstacles)
    if touching:
        out["touching"] = True
    if uncertainty == "on":
        out["uncertainty"] = "on"
    if planner != "rrtconnect":
        out["planner"] = planner
    level = sensing_kb.level(sensing)          # a bad level: before any work
    if not level.ideal:
        out["sensing"] = level.name
    return out


def provenance(run_settings: dict[str, Any]) -> dict[str, Any]:
    """Return the provenance of a run with these settings, made now with this code."""
    from iras.kb import kb_digest

    return {"code": code_digest(), "rules": rules_digest(run_settings["rules"]),
            "kb": kb_digest(), "settings": dict(run_settings)}


def write_json_atomic(path: Path, data: Any) -> None:
    """Write `data` as JSON to `path` through a unique temporary file and os.replace."""
    from iras.kb.files import write_atomic

    write_atomic(path, json.dumps(data, indent=2, default=str))


def read_json(path: Path) -> Any:
    """Return the JSON in `path`, or None when it is missing or not JSON."""
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):
        return None


REPORT_FIELDS = ("seed", "success", "actions", "failure", "provenance", "wall_seconds")


def complete_report(path: Path, seed: int, current: dict[str, Any]) -> dict[str, Any] | None:
    """Return the report in `path` if it is complete, of `seed`, and made as `current` says."""
    rep = read_json(path)
    if not isinstance(rep, dict) or any(k not in rep for k in REPORT_FIELDS):
        return None
    if rep["seed"] != seed or rep["provenance"] != current:
        return None
    return rep


def foreign_settings(out: Path, current: dict[str, Any]) -> str | None:
    """Return why `out` holds a batch of other settings than `current` (None: it does not).

    Looks at summary.json and at every seed_*/report.json: a report made with other code, rules
    or kb is only stale (it is rerun), but other settings mean another experiment."""
    summary = out / "summary.json"
    if summary.exists():
        data = read_json(summary)
        if not isinstance(data, dict) or not isinstance(data.get("batch"), dict):
            return f"{summary} is not a summary of this iras version's batches"
        theirs = (data["batch"].get("provenance") or {}).get("settings")
        if theirs != current:
            return f"{summary} was made with other settings ({_differ(theirs, current)})"
    for rep_path in sorted(out.glob("seed_*/report.json")):
        rep = read_json(rep_path)
        theirs = ((rep or {}).get("provenance") or {}).get("settings") \
            if isinstance(rep, dict) else None
        if isinstance(rep, dict) and theirs != current:
            return f"{rep_path} was made with other settings ({_differ(theirs, current)})"
    return None


def _differ(theirs: Any, ours: dict[str, Any]) -> str:
    if not isinstance(theirs, dict):
        return "none recorded"
    keys = [k for k in sorted(set(theirs) | set(ours)) if theirs.get(k) != ours.get(k)]
    return ", ".join(f"{k}: {theirs.get(k)!r} there, {ours.get(k)!r} now" for k in keys)
