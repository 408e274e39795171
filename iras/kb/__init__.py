"""The cell's static knowledge base (Sec. II), loaded from the top-level kb/ folder."""

from iras.kb.loader import (
    Face,
    Fiducial,
    Fixture,
    Kb,
    Part,
    default_root,
    get_kb,
    kb_digest,
    load_kb,
    package_root,
    use_root,
)

__all__ = ["Face", "Fiducial", "Fixture", "Kb", "Part", "default_root", "get_kb", "kb_digest",
           "load_kb", "package_root", "use_root"]
