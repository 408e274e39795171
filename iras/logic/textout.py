"""Writing engine text to a host text stream, lone surrogates included.

An atom may hold any code 0..0x10FFFF, lone surrogates (0xD800-0xDFFF) too, which a UTF-8
text stream refuses (UnicodeEncodeError). As SWI-Prolog does, such a character goes out as the
three bytes of its code (UTF-8 with surrogatepass) when the stream has a byte buffer, else as
a \\x...\\ escape; the rest of the text is written unchanged.
"""

from __future__ import annotations


def write_text(stream, s: str) -> None:
    """Write s to a text stream (sys.stdout-like); never raises UnicodeEncodeError."""
    try:
        stream.write(s)
        return
    except UnicodeEncodeError:
        pass
    enc = getattr(stream, "encoding", None) or "utf-8"
    buf = getattr(stream, "buffer", None)
    if buf is not None and enc.lower().replace("-", "") == "utf8":
        stream.flush()
        buf.write(s.encode("utf-8", "surrogatepass"))
        buf.flush()
        return
    stream.write(s.encode(enc, "backslashreplace").decode(enc))
