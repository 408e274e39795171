"""Annotated pictures of a locate, as in Fig. 16: overhead centroids, gripper-view boundary,
principal axes of the visible face and the fiducial search line along the corner bisector."""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

GREEN, RED, CYAN, YELLOW, MAGENTA = (0, 220, 0), (230, 40, 40), (0, 220, 220), (240, 220, 0), (230, 0, 230)


def _pt(p) -> tuple[int, int]:
    return round(float(p[0])), round(float(p[1]))


def overhead_picture(image: np.ndarray, blobs: list) -> np.ndarray:
    """Draw each blob's outline and centroid cross (red when flagged touching)."""
    out = np.ascontiguousarray(image.copy())
    for b in blobs:
        col = RED if b.touching else GREEN
        if b.contour is not None:
            cv2.polylines(out, [np.round(b.contour).astype(np.int32).reshape(-1, 1, 2)], True, col, 1)
        cv2.drawMarker(out, _pt(b.centroid_px), col, cv2.MARKER_CROSS, 12, 1)
        cv2.putText(out, b.part or "?", (_pt(b.centroid_px)[0] + 6, _pt(b.centroid_px)[1] - 6),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.4, col, 1)
    return out


def gripper_picture(image: np.ndarray, obs: Any, rec: Any) -> np.ndarray:
    """Draw the boundary, the top face's principal axes and the fiducial search line."""
    out = np.ascontiguousarray(image.copy())
    if obs is None or not obs.ok:
        return out
    cv2.polylines(out, [np.round(obs.outline).astype(np.int32).reshape(-1, 1, 2)], True, GREEN, 1)
    if obs.top_outline is not None:
        cv2.polylines(out, [np.round(obs.top_outline).astype(np.int32).reshape(-1, 1, 2)], True, CYAN, 1)
        pts = obs.top_outline
        c = pts.mean(axis=0)
        cov = np.cov((pts - c).T)
        w, V = np.linalg.eigh(cov)
        for k in range(2):
            d = V[:, k] * 2.0 * np.sqrt(max(w[k], 1.0))
            cv2.line(out, _pt(c - d), _pt(c + d), YELLOW, 1)
    quad = rec.extra.get("quad") if rec is not None else None
    if quad is not None and obs.mark_centroid is not None:
        k = int(np.argmin(np.linalg.norm(quad - obs.mark_centroid, axis=1)))
        a, prev, nxt = quad[k], quad[k - 1], quad[(k + 1) % 4]
        bis = (prev - a) / np.linalg.norm(prev - a) + (nxt - a) / np.linalg.norm(nxt - a)
        bis /= np.linalg.norm(bis)
        L = 0.5 * min(np.linalg.norm(prev - a), np.linalg.norm(nxt - a))
        cv2.line(out, _pt(a), _pt(a + L * bis), MAGENTA, 1)
        for q in quad:
            cv2.drawMarker(out, _pt(q), RED, cv2.MARKER_TILTED_CROSS, 8, 1)
    if obs.mark is not None:
        cv2.polylines(out, [np.round(obs.mark).astype(np.int32).reshape(-1, 1, 2)], True, MAGENTA, 1)
    label = f"{rec.stable_class}" if rec is not None and rec.stable_class else "?"
    cv2.putText(out, label, (8, 18), cv2.FONT_HERSHEY_SIMPLEX, 0.5, GREEN if rec.ok else RED, 1)
    return out


def write(path: str, image_rgb: np.ndarray) -> None:
    """Write an RGB image (cv2 wants BGR)."""
    cv2.imwrite(str(path), np.ascontiguousarray(image_rgb[:, :, ::-1]))
