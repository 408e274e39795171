"""Plan reuse (Sec. VII: one plan serves every instance of the same assembly).

Plans are stored as JSON under $IRAS_CACHE/plans or <project>/.iras-cache/plans, keyed by the
goal text, the rule set digest, the kb digest and the digest of the planner's own code: editing
a rule, a kb file or the planner changes the key, so a stale plan is never found.

Each entry checks itself. What the data is (one file <key>.json):
  {"format": ENTRY_FORMAT, "key": str, "inputs": {"goal_text", "rules_digest", "kb_digest",
   "code_digest"}, "content_digest": sha256 of the canonical JSON of "plan", "plan": {...}}
An entry that fails any check (half-written, edited, another key's, another planner's) is a
miss with a logged reason: the caller replans and overwrites it. Writers never share a file:
each writes a unique temporary file in the folder and publishes it with an atomic os.replace,
unless an equal valid entry is already there (compare-on-publish). A folder that cannot be
written means "planned, not cached" with a warning, never an abort.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from dataclasses import dataclass
from pathlib import Path

from iras.kb.files import content_digest, write_atomic
from iras.planning.code_digest import planner_code_digest
from iras.planning.plan import TaskPlan

ENTRY_FORMAT = "iras-plan-cache/2"

log = logging.getLogger("iras.planning.cache")


def default_dir() -> Path:
    env = os.environ.get("IRAS_CACHE")
    if env:
        return Path(env) / "plans"
    return Path(__file__).resolve().parents[2] / ".iras-cache" / "plans"


def plan_key(goal_text: str, rules_digest: str, kb_digest: str,
             code_digest: str | None = None) -> str:
    """Return the cache key; `code_digest` defaults to the running planner's code digest."""
    code = planner_code_digest() if code_digest is None else code_digest
    h = hashlib.sha256(f"{goal_text}\x00{rules_digest}\x00{kb_digest}\x00{code}".encode())
    return h.hexdigest()[:24]


@dataclass(frozen=True)
class Lookup:
    """What a cache lookup found: a plan, or None and why (reason "" on a plain miss)."""
    plan: TaskPlan | None
    reason: str = ""


class PlanCache:
    """A folder of self-checking plans by key; a failed check is a miss with a reason."""

    def __init__(self, folder: str | Path | None = None) -> None:
        self.folder = Path(folder) if folder is not None else default_dir()
        self.hits = 0
        self.misses = 0
        self.last_reason = ""

    def path(self, key: str) -> Path:
        return self.folder / f"{key}.json"

    def lookup(self, key: str) -> Lookup:
        """Return the valid entry for `key`, or no plan and the reason it was refused."""
        p = self.path(key)
        try:
            raw = p.read_bytes()
        except (FileNotFoundError, NotADirectoryError):
            return Lookup(None)
        except OSError as exc:
            return Lookup(None, f"cannot read: {exc.strerror or exc}")
        return _decode(raw, key)

    def load(self, key: str) -> TaskPlan | None:
        """Return the cached plan for `key`, or None (a refused entry is logged: replan)."""
        found = self.lookup(key)
        self.last_reason = found.reason
        if found.plan is None:
            self.misses += 1
            if found.reason:
                log.warning("plan cache: %s: %s; replanning", self.path(key), found.reason)
            return None
        self.hits += 1
        return found.plan

    def store(self, key: str, plan: TaskPlan, inputs: dict[str, str] | None = None) -> bool:
        """Publish `plan` under `key`; False (with a warning) when the folder is unwritable.

        `inputs` are the key's parts (goal_text, rules_digest, kb_digest, code_digest); by
        default the plan's own, and the goal text only when they give `key`."""
        text = encode_entry(key, plan, inputs)
        target = self.path(key)
        same = self.lookup(key)
        if same.plan is not None and same.plan == plan:
            return True                        # compare-on-publish: an equal entry is there
        try:
            write_atomic(target, text)
        except OSError as exc:
            log.warning("plan cache: %s: cannot write (%s): planned, not cached",
                        self.folder, exc.strerror or exc)
            self.last_reason = f"cannot write: {exc.strerror or exc}"
            return False
        return True


def encode_entry(key: str, plan: TaskPlan, inputs: dict[str, str] | None = None) -> str:
    """Return the text of the self-checking cache entry for `plan` under `key`."""
    body = plan.to_dict()
    inp = dict(inputs) if inputs else {}
    inp.setdefault("rules_digest", plan.rules_digest)
    inp.setdefault("kb_digest", plan.kb_digest)
    inp.setdefault("code_digest", planner_code_digest())
    if "goal_text" not in inp:
        from iras.planning.solver import goal_text

        text = goal_text(plan.goal_term)
        if plan_key(text, inp["rules_digest"], inp["kb_digest"], inp["code_digest"]) == key:
            inp["goal_text"] = text
    entry = {"format": ENTRY_FORMAT, "key": key, "inputs": inp,
             "content_digest": content_digest(body), "plan": body}
    return json.dumps(entry, indent=1, ensure_ascii=False) + "\n"


def _decode(raw: bytes, key: str) -> Lookup:
    """Check one entry's bytes against `key` and the running planner; never raises."""
    try:
        entry = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        return Lookup(None, f"not a JSON entry ({type(exc).__name__}: half-written or garbage)")
    if not isinstance(entry, dict) or entry.get("format") != ENTRY_FORMAT:
        return Lookup(None, f"not a {ENTRY_FORMAT} entry")
    body, inputs = entry.get("plan"), entry.get("inputs")
    if not isinstance(body, dict) or not isinstance(inputs, dict) or \
            not all(isinstance(v, str) for v in inputs.values()):
        return Lookup(None, "entry has the wrong shape")
    if entry.get("key") != key:
        return Lookup(None, f"entry is for key {entry.get('key')!r}, not {key!r}")
    if entry.get("content_digest") != content_digest(body):
        return Lookup(None, "content digest mismatch (the plan was edited or damaged)")
    code = planner_code_digest()
    if inputs.get("code_digest") != code:
        return Lookup(None, f"planned by other planner code ({inputs.get('code_digest')!r}, "
                            f"now {code!r})")
    if "goal_text" in inputs and plan_key(inputs["goal_text"], inputs.get("rules_digest", ""),
                                          inputs.get("kb_digest", ""), code) != key:
        return Lookup(None, "the entry's inputs do not give its key")
    try:
        plan = TaskPlan.from_dict(body)
    except (KeyError, TypeError, ValueError, AttributeError, IndexError, RecursionError) as exc:
        return Lookup(None, f"plan does not decode ({type(exc).__name__}: {exc})")
    if plan.rules_digest != inputs.get("rules_digest") or \
            plan.kb_digest != inputs.get("kb_digest"):
        return Lookup(None, "the plan's rule or kb digest differs from the entry's inputs")
    return Lookup(plan)
