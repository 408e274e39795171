"""`iras kb show PART`: print what `iras kb build` derived for a part and render a PNG sheet."""

from __future__ import annotations

from pathlib import Path

from iras.kb import derived as D
from iras.kb import loader


def describe(record: dict) -> list[str]:
    """Return the printed lines of a derived record."""
    out = [f"part {record['part']} (description digest {record['digest']})"]
    out.append("hull faces (COM margin, tipping angle):")
    for c in record.get("candidates", []):
        verdict = "stable" if c["stable"] else f"not stable: {c['reason']}"
        out.append(f"  {c['face'] or '?':<8} margin {1000 * c['margin']:6.1f} mm  "
                   f"tip {c['tip_deg']:5.1f} deg  {verdict}")
    dr = record.get("drops", {})
    out.append(f"stable pose classes (released {dr.get('tilt_deg', 0):g} deg off the face "
               f"in the cell, four ways):")
    for cls, face in sorted(record["stable_poses"].items()):
        ends = dr.get("tilted", {}).get(face, [])
        out.append(f"  {cls:<14} on {face:<8} came back {sum(e == face for e in ends)}/{len(ends)}")
    if dr.get("random"):
        out.append("random drops ended on: " + ", ".join(f"{f} x{n}"
                                                        for f, n in dr["random"].items())
                   + (f" (unpredicted: {', '.join(dr['unpredicted'])})"
                      if dr.get("unpredicted") else ""))
    for c in record.get("classes", []):
        out.append(f"  merged class {c['name']}: {', '.join(c['merged'])}, yaw period "
                   f"{c['yaw_period_deg']:g} deg")
    out.append(f"placements: {len(record.get('placements', []))}")
    g = record.get("grasps", {})
    out.append(f"grasps: {g.get('n', 0)} ({g.get('classes', 0)} physical), by faces "
               + ", ".join(f"{k} {v}" for k, v in g.get("by_faces", {}).items())
               + f"; widths {', '.join(f'{1000 * w:.1f}' for w in g.get('widths', []))} mm")
    for pair, why in g.get("excluded", []):
        out.append(f"  excluded {pair}: {why}")
    gr = record.get("graph", {})
    out.append(f"G*: {gr.get('vertices', 0)} vertices ({gr.get('with_grasps', 0)} with grasps), "
               f"{gr.get('arcs', 0)} arcs, {gr.get('components', 0)} component(s)")
    b = record.get("bodies", {})
    out.append(f"cell body: {b.get('urdf', '?')}, {b.get('collision_boxes', 0)} collision boxes, "
               f"holes {', '.join(b.get('holes', [])) or 'none'}")
    out.append(f"vision silhouettes: {', '.join(sorted(record.get('silhouettes', {})))}")
    return out


def show(root: Path, part: str, png: Path | None = None) -> int:
    """Print the derived record of `part` under kb folder `root` and render its sheet."""
    kb = loader.load_kb(root, derived=False)
    p = kb.part(part)
    record = D.read(root, part, p.digest)
    for line in describe(record):
        print(line)
    from iras.vision.sheet import render_sheet
    path = render_sheet(record, p.color, png or Path(f"/tmp/iras-kb-{part}.png"))
    print(f"sheet: {path}")
    return 0
