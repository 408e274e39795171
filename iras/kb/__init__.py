"""The cell's static knowledge base (Sec. II), loaded from the top-level kb/ folder."""

from iras.kb.loader import Kb, Part, Face, Fiducial, load_kb, get_kb, kb_digest, default_root

__all__ = ["Kb", "Part", "Face", "Fiducial", "load_kb", "get_kb", "kb_digest", "default_root"]
