"""The PNG and GIF encoders produce files a decoder reads back exactly."""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from iras.cell import pictures


def _png_chunks(data: bytes):
    assert data[:8] == pictures.PNG_SIGNATURE
    i, out = 8, []
    while i < len(data):
        (n,) = struct.unpack(">I", data[i:i + 4])
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n:i + 12 + n])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF
        out.append((kind, body))
        i += 12 + n
    return out


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 17), st.integers(1, 23), st.integers(0, 2**32 - 1))
def test_png_round_trip(h, w, seed):
    img = np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)
    chunks = _png_chunks(pictures.png_bytes(img))
    assert [k for k, _ in chunks] == [b"IHDR", b"IDAT", b"IEND"]
    assert struct.unpack(">IIBBBBB", chunks[0][1]) == (w, h, 8, 2, 0, 0, 0)
    raw = zlib.decompress(chunks[1][1])
    assert len(raw) == h * (1 + 3 * w)
    rows = np.frombuffer(raw, dtype=np.uint8).reshape(h, 1 + 3 * w)
    assert (rows[:, 0] == 0).all()
    assert np.array_equal(rows[:, 1:].reshape(h, w, 3), img)


def test_png_rejects_non_rgb():
    with pytest.raises(ValueError, match="HxWx3"):
        pictures.png_bytes(np.zeros((4, 4), dtype=np.uint8))


def _lzw_decode(data: bytes, min_code_size: int = 8) -> list[int]:
    """A plain GIF LZW decoder (the reference the encoder is checked against)."""
    clear, end = 1 << min_code_size, (1 << min_code_size) + 1
    bits = int.from_bytes(data, "little")
    nbits = len(data) * 8
    pos, width = 0, min_code_size + 1
    table: list[list[int]] = []
    out: list[int] = []
    prev: list[int] | None = None

    def reset():
        return [[i] for i in range(clear)] + [[], []]

    table = reset()
    while pos + width <= nbits:
        code = (bits >> pos) & ((1 << width) - 1)
        pos += width
        if code == clear:
            table, width, prev = reset(), min_code_size + 1, None
            continue
        if code == end:
            break
        if code < len(table):
            entry = table[code]
            if prev is not None:
                table.append(prev + [entry[0]])
        else:
            entry = prev + [prev[0]]
            table.append(entry)
        out += entry
        prev = entry
        if len(table) == (1 << width) and width < 12:
            width += 1
    return out


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 3000), st.integers(1, 255), st.integers(0, 2**32 - 1))
def test_lzw_round_trip(n, alphabet, seed):
    idx = np.random.default_rng(seed).integers(0, alphabet + 1, n).astype(np.uint8)
    assert _lzw_decode(pictures.lzw_encode(idx)) == idx.tolist()


def test_gif_structure_and_frames():
    frames = [np.full((6, 9, 3), v, dtype=np.uint8) for v in (0, 128, 255)]
    data = pictures.gif_bytes(frames, delay_cs=5)
    assert data[:6] == b"GIF89a" and data[-1:] == b"\x3b"
    assert struct.unpack("<HH", data[6:10]) == (9, 6)
    assert data.count(b"\x2c\x00\x00\x00\x00\x09\x00\x06\x00") == 3
    pal = pictures.gif_palette()
    assert pal.shape == (256, 3)
    q = pictures.quantise(frames[2])
    assert (pal[q] == 255).all()
