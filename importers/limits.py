"""Limits against hostile files: how big a drawing may be before the reader refuses it.

Each limit has a reader keyword (`importers.load(..., max_inserts=20000)`, `cad2robot.load` the
same) and a CLI flag of the shared reader options (`--max-inserts 20000`); `LIMIT_OPTIONS` is the
one table of them. Exceeding one is an InputError at the place that exceeds it, raised before the
work it would cost is done (block expansions are counted on the block graph first).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from .errors import InputError


@dataclass(frozen=True)
class ReaderLimits:
    max_file_mb: float = 256.0  # file size, MB (10^6 bytes)
    max_entities: int = 5_000_000  # entities (curves, faces, points) after block expansion
    max_block_depth: int = 32  # INSERTs nested in blocks inserted in blocks ...
    max_inserts: int = 5_000  # block placements made by INSERT/MINSERT (a MINSERT counts rows x columns)
    max_coordinate_mm: float = 1e7  # |x|, |y|, |z| of any placed point, mm (10 km)


# keyword -> (CLI flag, what it limits); the keywords are ReaderLimits' fields
LIMIT_OPTIONS = {
    "max_file_mb": ("--max-file-mb", "file size in MB"),
    "max_entities": ("--max-entities", "entities after block expansion"),
    "max_block_depth": ("--max-block-depth", "block nesting depth"),
    "max_inserts": ("--max-inserts", "block placements by INSERT/MINSERT"),
    "max_coordinate_mm": ("--max-coordinate-mm", "largest |coordinate| in mm"),
}
assert set(LIMIT_OPTIONS) == {f.name for f in fields(ReaderLimits)}

DEFAULT_LIMITS = ReaderLimits()


def reader_limits(file: str | None = None, **given) -> ReaderLimits:
    """ReaderLimits from keywords (None keeps the default); InputError naming the option for a bad value."""
    values = {}
    for name, value in given.items():
        if value is None:
            continue
        flag, what = LIMIT_OPTIONS[name]
        integer = isinstance(getattr(DEFAULT_LIMITS, name), int)
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
        if ok and integer and float(value) != int(value):
            ok = False
        if not ok:
            kind = "a positive whole number" if integer else "a positive number"
            raise InputError(f"{flag} {value!r} ({what}) is not {kind}", file=file,
                             hint=f"the default is {flag} {getattr(DEFAULT_LIMITS, name):g}")
        values[name] = int(value) if integer else float(value)
    return ReaderLimits(**values)


def raise_hint(name: str, limits: ReaderLimits) -> str:
    """'raise it with --max-inserts N' for the message of a tripped limit."""
    flag, _ = LIMIT_OPTIONS[name]
    value = getattr(limits, name)
    return f"if the drawing is meant to be this big, raise the limit with {flag} (now {value:g})"
