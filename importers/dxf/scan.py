"""Bytes-level scanning with numpy: line bounds, group-code keys and exact decimal parsing.

The fast path of `tags` for ASCII files; anything it cannot decide exactly is left to Python.
"""

from __future__ import annotations

import numpy as np

_ONES = np.uint64(0x0101010101010101)
_HIGHS = np.uint64(0x8080808080808080)
_ZEROS = np.uint64(0x3030303030303030)  # eight ASCII '0'
_DOTS = np.uint64(0x2E2E2E2E2E2E2E2E)
_ADD46 = np.uint64(0x4646464646464646)
_BYTE_INDEX = np.uint64(0x0001020304050607)  # de Bruijn-like: top byte of (2^(8k) * this) is k
_HASH = np.uint64(0x9E3779B97F4A7C15)
_ALL = np.uint64((1 << 64) - 1)
# KEEP_TOP[k]: mask of the top k bytes of a little-endian word (its last k characters)
_KEEP_TOP = np.array([0] + [((1 << (8 * k)) - 1) << (8 * (8 - k)) for k in range(1, 9)], dtype=np.uint64)
# KEEP_LOW[k]: mask of the low k bytes (the first k characters)
_KEEP_LOW = np.array([(1 << (8 * k)) - 1 for k in range(8)] + [(1 << 64) - 1], dtype=np.uint64)
_POW10_INT = np.array([10 ** k for k in range(20)], dtype=np.uint64)
_POW10_FLOAT = np.array([10.0 ** k for k in range(23)])  # exact: 10^22 < 2^53 * 2^22
_TWO53 = np.uint64(1 << 53)
SAFE_MARGIN = 24  # bytes a word gather may read before a line start or after its end
# the fast path works on files of at least this many bytes; shorter ones (`0\nEOF\n`) go to the
# text path: every gather below indexes the word view, which is empty for a file under 8 bytes
MIN_BYTES = 2 * SAFE_MARGIN + 16


def words(data: bytes) -> np.ndarray:
    """Unaligned little-endian uint64 view: element i holds bytes i .. i+7 (no copy)."""
    return np.ndarray(shape=(max(len(data) - 7, 0),), dtype="<u8", buffer=data, offset=0, strides=(1,))


def line_bounds(buf: np.ndarray, has_cr: bool) -> tuple[np.ndarray, np.ndarray]:
    """(start, end) byte offsets of every line as `text.replace("\\r\\n", "\\n").split("\\n")`
    gives them: end excludes the newline and one carriage return right before it."""
    newlines = np.flatnonzero(buf == 10)
    starts = np.empty(len(newlines) + 1, dtype=np.int64)
    starts[0] = 0
    starts[1:] = newlines + 1
    ends = np.empty(len(newlines) + 1, dtype=np.int64)
    ends[:-1] = newlines
    ends[-1] = len(buf)
    if has_cr and len(newlines):
        before = newlines - 1
        cr = np.zeros(len(newlines), dtype=bool)
        inside = before >= 0
        cr[inside] = buf[before[inside]] == 13
        ends[:-1] -= cr
    return starts, ends


def _low_bytes(word: np.ndarray, count: np.ndarray) -> np.ndarray:
    """`word` with only its low `count` (0..8) bytes kept (a shift by 64 gives 0 in numpy)."""
    return word & (_ALL >> ((np.uint64(8) - count.astype(np.uint64)) * np.uint64(8)))


def short_keys(word_view: np.ndarray, starts: np.ndarray, ends: np.ndarray):
    """A uint64 key per line that identifies its bytes exactly when it is 1..7 bytes long
    (content in the low bytes, the length in the top byte); `ok` is False for other lines."""
    width = ends - starts
    if len(word_view) == 0:
        return np.zeros(len(starts), dtype=np.uint64), np.zeros(len(starts), dtype=bool)
    ok = (width >= 1) & (width <= 7) & (starts + 8 <= len(word_view) + 7)
    if not ok.all():
        starts = np.where(ok, starts, 0)
        width = np.where(ok, width, 0)
    keys = _low_bytes(word_view[starts], width)
    keys |= width.astype(np.uint64) << np.uint64(56)
    return keys, ok


def distinct_keys(keys: np.ndarray, ok: np.ndarray):
    """(slot per line, table of keys per slot, lines whose slot is not exact) by hashing:
    a file has few distinct spellings of group codes, so collisions are rare."""
    slots = ((keys * _HASH) >> np.uint64(48)).astype(np.int64)
    table = np.zeros(1 << 16, dtype=np.uint64)
    table[slots[ok]] = keys[ok]
    exact = ok & (table[slots] == keys)
    return slots, table, np.flatnonzero(~exact)


def intern_lines(word_view: np.ndarray, cut, starts: np.ndarray, ends: np.ndarray) -> list:
    """cut(starts[i], ends[i]) (the str of line i) for every i, as a list in which equal lines share one str.

    Layer names and entity types repeat over the whole file: lines of up to 32 bytes are
    grouped by their bytes in bulk (hash, then an exact compare with the slot's owner), so
    only one str per distinct line is cut; the rest are cut one by one."""
    count = len(starts)
    if count == 0:
        return []
    if len(word_view) == 0:
        return [cut(a, b) for a, b in zip(starts.tolist(), ends.tolist())]
    width = ends - starts
    ok = (width <= 32) & (starts + 40 <= len(word_view) + 7)
    safe_starts = np.where(ok, starts, 0)
    safe_width = np.where(ok, width, 0)
    n_words = (int(safe_width.max()) + 7) // 8
    words = []
    key = safe_width.astype(np.uint64)
    for j in range(n_words):
        w = _low_bytes(word_view[safe_starts + 8 * j], np.clip(safe_width - 8 * j, 0, 8))
        words.append(w)
        key = (key * _HASH) ^ w
    slots = ((key * _HASH) >> np.uint64(47)).astype(np.int64)
    owner = np.full(1 << 17, -1, dtype=np.int64)
    owner[slots[ok]] = np.flatnonzero(ok)
    rep = owner[slots]
    safe_rep = np.maximum(rep, 0)
    exact = ok & (rep >= 0) & (safe_width[safe_rep] == safe_width)
    for w in words:
        exact &= w[safe_rep] == w
    reps = np.flatnonzero(owner >= 0)
    strings = {}
    for slot, line in zip(reps.tolist(), owner[reps].tolist()):
        strings[slot] = cut(int(starts[line]), int(ends[line]))
    out = list(map(strings.get, np.where(exact, slots, -1).tolist()))
    others = np.flatnonzero(~exact)
    for i, a, b in zip(others.tolist(), starts[others].tolist(), ends[others].tolist()):
        out[i] = cut(a, b)
    return out


def ascii_keys(keys: np.ndarray) -> np.ndarray:
    """Whether each `short_keys` key holds ASCII bytes only (its length byte always is)."""
    return (keys & np.uint64(0x0080808080808080)) == 0


def key_text(key: int) -> str:
    width = key >> 56
    return (key & ((1 << (8 * width)) - 1)).to_bytes(width, "little").decode("ascii")


def _swar_digits(x: np.ndarray):
    """Value of eight ASCII digits (first character in the low byte) and whether all are digits."""
    bad = ((x + _ADD46) | (x - _ZEROS)) & _HIGHS
    x = x - _ZEROS
    x = (x * np.uint64(10) + (x >> np.uint64(8))) & np.uint64(0x00FF00FF00FF00FF)
    x = (x * np.uint64(100) + (x >> np.uint64(16))) & np.uint64(0x0000FFFF0000FFFF)
    x = (x * np.uint64(10000) + (x >> np.uint64(32))) & np.uint64(0x00000000FFFFFFFF)
    return x, bad == 0


def _run_value(word_view, run_end, count):
    """Integer value of the `count` (0..16) ASCII digits that end at byte `run_end`, and whether
    they all are digits. Bytes before the run are replaced by '0' before converting."""
    keep = _KEEP_TOP[np.minimum(count, 8)]
    low = (word_view[run_end - 8] & keep) | (_ZEROS & ~keep)
    value, ok = _swar_digits(low)
    if count.max() > 8:
        keep = _KEEP_TOP[np.clip(count - 8, 0, 8)]
        high = (word_view[run_end - 16] & keep) | (_ZEROS & ~keep)
        high_value, high_ok = _swar_digits(high)
        value += high_value * np.uint64(100_000_000)
        ok &= high_ok
    return value, ok


def _first_dot(word_view, at, blocks):
    """Index (0 .. 8 * blocks - 1, or 8 * blocks) of the first '.' in the 8 * blocks bytes from `at`."""
    index = np.full(len(at), 8 * blocks, dtype=np.int64)
    for block in range(blocks - 1, -1, -1):
        t = word_view[at + 8 * block] ^ _DOTS
        hits = (t - _ONES) & ~t & _HIGHS  # the lowest flagged byte is exactly the first '.'
        lowest = hits & (~hits + np.uint64(1))
        k = (((lowest >> np.uint64(7)) * _BYTE_INDEX) >> np.uint64(56)).astype(np.int64)
        index = np.where(hits != 0, k + 8 * block, index)
    return index


_CHUNK = 16384  # values per round: the temporaries stay in the cache and are reused


def parse_decimals(buf: np.ndarray, word_view: np.ndarray, starts: np.ndarray, ends: np.ndarray):
    """float() of the lines [starts, ends) where that is decidable exactly in bulk.

    Returns (values, exact): exact[i] is True when line i has the form `[-]digits[.digits]`
    with at least one digit, its digits as an integer M <= 2^53 and at most 16 digits after
    the point. Then M and 10^f are exact doubles and one IEEE division rounds correctly,
    which is what float() gives (Clinger's fast path). Other lines are left to float().
    """
    count = len(starts)
    values = np.zeros(count)
    exact = np.zeros(count, dtype=bool)
    if len(buf) < MIN_BYTES:
        return values, exact  # too short for the word reads around a line: all go to float()
    for lo in range(0, count, _CHUNK):
        hi = min(lo + _CHUNK, count)
        s, e = starts[lo:hi], ends[lo:hi]
        v, ok = _parse_short(buf, word_view, s, e)
        if not ok.all():
            again = np.flatnonzero(~ok)
            v[again], ok[again] = _parse_chunk(buf, word_view, s[again], e[again])
        values[lo:hi], exact[lo:hi] = v, ok
    return values, exact


def _parse_short(buf, word_view, s, e):
    """The common case of `_parse_chunk` with fewer operations: at most 8 digits before the
    point and 7 after it (the point within the last 8 bytes), so M < 10^15 < 2^53."""
    ok = (s >= 16) & (e + SAFE_MARGIN <= len(buf)) & (e > s)
    if not ok.all():
        s = np.where(ok, s, 16)
        e = np.where(ok, e, 17)
    negative = buf[s] == 45
    a = s + negative
    last = word_view[e - 8]
    t = last ^ _DOTS
    hits = (t - _ONES) & ~t & _HIGHS  # the lowest flagged byte is exactly the first '.' in it
    lowest = hits & (~hits + np.uint64(1))
    k = (((lowest >> np.uint64(7)) * _BYTE_INDEX) >> np.uint64(56)).astype(np.int64)
    point = e - 8 + k
    has_dot = (hits != 0) & (point >= a)
    point = np.where(has_dot, point, e)
    n_frac = np.where(has_dot, 7 - k, 0)
    n_int = point - a
    ok &= (n_int <= 8) & (n_int + n_frac >= 1)
    n_int = np.clip(n_int, 0, 8)
    keep = _ALL << (np.uint64(64) - n_frac.astype(np.uint64) * np.uint64(8))
    frac_value, frac_ok = _swar_digits((last & keep) | (_ZEROS & ~keep))
    keep = _ALL << (np.uint64(64) - n_int.astype(np.uint64) * np.uint64(8))
    int_value, int_ok = _swar_digits((word_view[point - 8] & keep) | (_ZEROS & ~keep))
    ok &= int_ok & frac_ok
    v = (int_value * _POW10_INT[n_frac] + frac_value).astype(np.float64) / _POW10_FLOAT[n_frac]
    np.negative(v, out=v, where=negative)
    return v, ok


def _parse_chunk(buf, word_view, s, e):
    width = e - s
    ok = (width >= 1) & (width <= 24) & (s >= 16) & (e + SAFE_MARGIN <= len(buf))
    if not ok.all():
        s = np.where(ok, s, 16)
        e = np.where(ok, e, 17)
        width = e - s
    negative = buf[s] == 45
    a = s + negative
    blocks = (int(width.max()) + 7) // 8
    dot = a + _first_dot(word_view, a, blocks)
    has_dot = dot < e
    point = np.where(has_dot, dot, e)
    n_int = point - a
    n_frac = np.where(has_dot, e - point - 1, 0)
    ok &= (n_int <= 16) & (n_frac <= 16) & (n_int + n_frac >= 1) & (n_int + n_frac <= 19)
    if not ok.all():
        n_int = np.where(ok, n_int, 0)
        n_frac = np.where(ok, n_frac, 0)
    int_value, int_ok = _run_value(word_view, point, n_int)
    frac_value, frac_ok = _run_value(word_view, e, n_frac)
    ok &= int_ok & frac_ok
    mantissa = int_value * _POW10_INT[n_frac] + frac_value  # < 10^19 < 2^64 when ok
    ok &= mantissa <= _TWO53
    v = mantissa.astype(np.float64) / _POW10_FLOAT[n_frac]
    np.negative(v, out=v, where=negative)
    return v, ok
