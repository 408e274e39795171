"""Pictures of a run without new dependencies: a PNG encoder (zlib) and an animated GIF (LZW).

PNG: 8-bit RGB, filter type 0 on every row, one IDAT chunk. GIF: a fixed 6x7x6 colour cube
(252 colours) plus grey levels, frames coded with variable-length LZW (GIF89a, looping).
A snapshot taken after the arm planner (iras.motion) planned a motion shows the tool's path of
each such motion as a magenta polyline (projected through the overhead camera's model).
"""

from __future__ import annotations

import itertools
import struct
import zlib
from pathlib import Path

import numpy as np

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PATH_COLOUR = (255, 0, 255)       # planned tool paths in the snapshots


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def png_bytes(image: np.ndarray) -> bytes:
    """Return the PNG encoding of an (H, W, 3) uint8 RGB image."""
    img = np.ascontiguousarray(image, dtype=np.uint8)
    if img.ndim != 3 or img.shape[2] != 3:
        raise ValueError(f"expected an HxWx3 image, got shape {img.shape}")
    h, w, _ = img.shape
    raw = np.zeros((h, 1 + 3 * w), dtype=np.uint8)
    raw[:, 1:] = img.reshape(h, 3 * w)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return (PNG_SIGNATURE + _chunk(b"IHDR", ihdr)
            + _chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + _chunk(b"IEND", b""))


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB image as PNG and return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(png_bytes(image))
    return path


# GIF -------------------------------------------------------------------------------------------
_LEVELS = (6, 7, 6)


def gif_palette() -> np.ndarray:
    """Return the fixed 256x3 palette: a 6x7x6 colour cube then grey levels."""
    r, g, b = (np.round(np.linspace(0, 255, n)).astype(int) for n in _LEVELS)
    cube = np.array([(x, y, z) for x in r for y in g for z in b], dtype=np.uint8)
    greys = np.linspace(0, 255, 256 - len(cube)).round().astype(np.uint8)
    return np.vstack([cube, np.stack([greys] * 3, axis=1)])


def quantise(image: np.ndarray) -> np.ndarray:
    """Map an RGB image to palette indices (nearest cube colour)."""
    img = np.asarray(image, dtype=np.int32)
    idx = [np.clip(np.round(img[..., i] * (n - 1) / 255.0), 0, n - 1).astype(np.int32)
           for i, n in enumerate(_LEVELS)]
    return (idx[0] * (_LEVELS[1] * _LEVELS[2]) + idx[1] * _LEVELS[2] + idx[2]).astype(np.uint8)


def lzw_encode(indices: np.ndarray, min_code_size: int = 8) -> bytes:
    """Return the GIF LZW code stream (variable-width codes, LSB first) of palette indices."""
    clear, end = 1 << min_code_size, (1 << min_code_size) + 1
    out = bytearray()
    acc = nbits = 0

    def emit(code: int, width: int) -> None:
        nonlocal acc, nbits
        acc |= code << nbits
        nbits += width
        while nbits >= 8:
            out.append(acc & 0xFF)
            acc >>= 8
            nbits -= 8

    table: dict[tuple[int, int], int] = {}
    width, next_code = min_code_size + 1, end + 1
    emit(clear, width)
    data = np.asarray(indices, dtype=np.uint8).ravel().tolist()
    prefix = data[0]
    for k in data[1:]:
        key = (prefix, k)
        code = table.get(key)
        if code is not None:
            prefix = code
            continue
        emit(prefix, width)
        if next_code < 4096:
            table[key] = next_code
            next_code += 1
            if next_code > (1 << width) and width < 12:
                width += 1
        else:
            emit(clear, width)
            table.clear()
            width, next_code = min_code_size + 1, end + 1
        prefix = k
    emit(prefix, width)
    emit(end, width)
    if nbits:
        out.append(acc & 0xFF)
    return bytes(out)


def gif_bytes(frames: list[np.ndarray], delay_cs: int = 20) -> bytes:
    """Return an animated, looping GIF of RGB frames (all the same size)."""
    if not frames:
        raise ValueError("no frames")
    h, w = frames[0].shape[:2]
    out = bytearray(b"GIF89a" + struct.pack("<HHBBB", w, h, 0xF7, 0, 0))
    out += gif_palette().tobytes()
    out += b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00"
    for f in frames:
        out += b"\x21\xf9\x04\x00" + struct.pack("<H", delay_cs) + b"\x00\x00"
        out += b"\x2c" + struct.pack("<HHHHB", 0, 0, w, h, 0) + b"\x08"
        data = lzw_encode(quantise(f))
        for i in range(0, len(data), 255):
            chunk = data[i:i + 255]
            out += bytes([len(chunk)]) + chunk
        out += b"\x00"
    out += b"\x3b"
    return bytes(out)


def write_gif(path: str | Path, frames: list[np.ndarray], delay_cs: int = 20) -> Path:
    """Write an animated GIF and return the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(gif_bytes(frames, delay_cs))
    return path


def pixels_from_world(K: np.ndarray, world_from_camera: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Return the (u, v) pixel coordinates (N, 2) of world points (N, 3) seen by a camera."""
    P = np.asarray(pts, dtype=float).reshape(-1, 3)
    cam = (np.linalg.inv(world_from_camera) @ np.c_[P, np.ones(len(P))].T)[:3].T
    z = np.where(cam[:, 2] > 1e-9, cam[:, 2], np.nan)
    return np.c_[K[0, 0] * cam[:, 0] / z + K[0, 2], K[1, 1] * cam[:, 1] / z + K[1, 2]]


def draw_polyline(image: np.ndarray, uv: np.ndarray, colour=PATH_COLOUR, width: int = 2) -> int:
    """Draw a polyline of pixel points into an RGB image in place; return the pixels set."""
    h, w = image.shape[:2]
    mask = np.zeros((h, w), dtype=bool)
    uv = np.asarray(uv, dtype=float)
    for a, b in itertools.pairwise(uv):
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            continue
        n = int(min(np.ceil(np.abs(b - a).max()), 4 * (w + h))) + 1
        t = np.linspace(0.0, 1.0, n)[:, None]
        p = np.rint(a + (b - a) * t).astype(int)
        for du in range(width):
            for dv in range(width):
                u, v = p[:, 0] + du, p[:, 1] + dv
                ok = (u >= 0) & (u < w) & (v >= 0) & (v < h)
                mask[v[ok], u[ok]] = True
    image[mask] = colour
    return int(mask.sum())


class Recorder:
    """Collect an overhead snapshot per executed action; write PNGs and a GIF on request."""

    def __init__(self, cell, folder: str | Path | None = None, every_action: bool = True):
        self.cell = cell
        self.folder = Path(folder) if folder is not None else None
        self.frames: list[np.ndarray] = []
        self.names: list[str] = []
        self._drawn = 0                   # arm planner records already drawn
        self.paths_drawn = 0              # planned motions drawn into snapshots so far
        if every_action:
            cell.hooks.append(self._hook)

    def _hook(self, cell, event: str, step) -> None:
        if event == "step_done":
            self.snap(type(step).__name__.lower())

    def snap(self, label: str) -> np.ndarray:
        """Take an overhead image now; write it as PNG if a folder was given."""
        from iras.cell.sensors import overhead_image
        img = overhead_image(self.cell)
        self._draw_planned(img)
        self.frames.append(img)
        self.names.append(label)
        if self.folder is not None:
            write_png(self.folder / f"{len(self.frames):03d}-{label}.png", img)
        return img

    def _draw_planned(self, img: np.ndarray) -> None:
        """Draw the tool paths of the motions planned since the last snapshot."""
        from iras.cell.sensors import camera_spec
        records = getattr(getattr(self.cell, "planner", None), "records", [])
        new, self._drawn = records[self._drawn:], len(records)
        planned = [r for r in new if r.kind == "planned" and r.tool_path is not None]
        if not planned:
            return
        spec = camera_spec(self.cell, "overhead")
        for r in planned:
            draw_polyline(img, pixels_from_world(spec.K, spec.world_from_camera, r.tool_path))
            self.paths_drawn += 1

    def write_gif(self, path: str | Path, delay_cs: int = 60) -> Path:
        """Write the frames so far as an animated GIF."""
        return write_gif(path, self.frames, delay_cs)
