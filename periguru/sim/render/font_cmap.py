"""Which characters a TrueType / OpenType font has glyphs for, read from its `cmap` table.

Pillow draws a missing character as the font's empty box (.notdef) and cannot say which characters
a font covers; this reads the Unicode subtables (formats 4 and 12) directly.
"""

from __future__ import annotations

import struct
from functools import lru_cache

# (platform, encoding) of the Unicode subtables, best first
_PREFERRED = ((3, 10), (0, 6), (0, 4), (3, 1), (0, 3), (0, 2), (0, 1), (0, 0))


def _table(data: bytes, tag: bytes) -> bytes:
    (count,) = struct.unpack_from(">H", data, 4)
    for i in range(count):
        name, _, offset, length = struct.unpack_from(">4sIII", data, 12 + 16 * i)
        if name == tag:
            return data[offset : offset + length]
    return b""


def _format4(table: bytes, at: int) -> set[int]:
    seg_x2 = struct.unpack_from(">H", table, at + 6)[0]
    n = seg_x2 // 2
    ends = struct.unpack_from(f">{n}H", table, at + 14)
    starts = struct.unpack_from(f">{n}H", table, at + 16 + seg_x2)
    deltas = struct.unpack_from(f">{n}h", table, at + 16 + 2 * seg_x2)
    range_at = at + 16 + 3 * seg_x2
    ranges = struct.unpack_from(f">{n}H", table, range_at)
    chars: set[int] = set()
    for i, (start, end, delta, offset) in enumerate(zip(starts, ends, deltas, ranges)):
        for code in range(start, end + 1):
            if code == 0xFFFF:
                continue
            if offset == 0:
                glyph = (code + delta) & 0xFFFF
            else:
                where = range_at + 2 * i + offset + 2 * (code - start)
                if where + 2 > len(table):
                    continue
                glyph = struct.unpack_from(">H", table, where)[0]
                glyph = (glyph + delta) & 0xFFFF if glyph else 0
            if glyph:
                chars.add(code)
    return chars


def _format12(table: bytes, at: int) -> set[int]:
    (groups,) = struct.unpack_from(">I", table, at + 12)
    chars: set[int] = set()
    for g in range(groups):
        start, end, first_glyph = struct.unpack_from(">III", table, at + 16 + 12 * g)
        chars.update(range(start + (1 if first_glyph == 0 else 0), end + 1))
    return chars


@lru_cache(maxsize=16)
def covered(path: str) -> frozenset[int]:
    """The code points the font at `path` maps to a real glyph (empty if it cannot be read)."""
    try:
        with open(path, "rb") as handle:
            data = handle.read()
        table = _table(data, b"cmap")
        if not table:
            return frozenset()
        (count,) = struct.unpack_from(">H", table, 2)
        subtables = {}
        for i in range(count):
            platform, encoding, offset = struct.unpack_from(">HHI", table, 4 + 8 * i)
            subtables.setdefault((platform, encoding), offset)
        for key in _PREFERRED:
            if key not in subtables:
                continue
            at = subtables[key]
            fmt = struct.unpack_from(">H", table, at)[0]
            if fmt == 12:
                return frozenset(_format12(table, at))
            if fmt == 4:
                return frozenset(_format4(table, at))
        return frozenset()
    except (OSError, struct.error):
        return frozenset()
