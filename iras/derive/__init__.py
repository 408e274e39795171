"""`iras kb build` and `iras kb show`: what the cell, the geometry and vision derive from the kb's
part descriptions (above iras.kb, iras.geometry, iras.cell and iras.vision, which it drives)."""
