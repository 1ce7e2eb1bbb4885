"""DXF bytes -> (group code, value) pairs: binary detection, header code page, decoding, lines.

The text layer of the reader; `reader` and `entities` work on the pair lists it returns.
"""

from __future__ import annotations

import codecs
import itertools
from operator import itemgetter
import re
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from cad2robot.core.errors import WarningRecord
from . import scan

BINARY_SENTINEL = b"AutoCAD Binary DXF"

# $INSUNITS -> (name, millimetres per drawing unit). Codes from the AutoCAD DXF Reference,
# HEADER section group codes ($INSUNITS, "Default drawing units for AutoCAD DesignCenter
# blocks"); factors from the unit definitions (inch = 25.4 mm exactly; US survey units from
# NIST Handbook 44 Appendix C: 1 survey foot = 1200/3937 m; 1 au = 149 597 870 700 m (IAU
# 2012 B2); 1 light year = 9 460 730 472 580 800 m; 1 parsec = 648000/pi au).
INSUNITS: dict[int, tuple[str, float]] = {
    1: ("inch", 25.4),
    2: ("foot", 304.8),
    3: ("mile", 1_609_344.0),
    4: ("mm", 1.0),
    5: ("cm", 10.0),
    6: ("m", 1000.0),
    7: ("km", 1_000_000.0),
    8: ("microinch", 25.4e-6),
    9: ("mil", 0.0254),
    10: ("yard", 914.4),
    11: ("angstrom", 1e-7),
    12: ("nanometer", 1e-6),
    13: ("micron", 1e-3),
    14: ("decimeter", 100.0),
    15: ("decameter", 10_000.0),
    16: ("hectometer", 100_000.0),
    17: ("gigameter", 1e12),
    18: ("astronomical unit", 149_597_870_700e3),
    19: ("light year", 9_460_730_472_580_800e3),
    20: ("parsec", 149_597_870_700e3 * 648_000.0 / np.pi),
    21: ("US survey foot", 1_200_000.0 / 3937.0),
    22: ("US survey inch", 100_000.0 / 3937.0),
    23: ("US survey yard", 3_600_000.0 / 3937.0),
    24: ("US survey mile", 6_336_000_000.0 / 3937.0),
}

_ESCAPE = re.compile(r"\\U\+([0-9A-Fa-f]{4})")


def decode_escapes(text: str) -> str:
    """Replace DXF `\\U+XXXX` escapes by their characters (surrogate pairs joined)."""
    if "\\U+" not in text and "\\u+" not in text:
        return text
    out = _ESCAPE.sub(lambda m: chr(int(m.group(1), 16)), text)
    if any(0xD800 <= ord(ch) <= 0xDFFF for ch in out):
        out = out.encode("utf-16", "surrogatepass").decode("utf-16", "replace")
    return out


def codec_for(acadver: str, codepage: str) -> tuple[str, str | None]:
    """Python codec for the file's text and a warning, or None.

    AC1021 (AutoCAD 2007) and later are UTF-8 whatever `$DWGCODEPAGE` says; before that the
    code page decides, and a missing, `UNDEFINED` or `ASCII` code page is read as cp1252
    (a superset of ASCII and the code page most such files were written in).
    """
    match = re.match(r"\s*AC(\d{4})", acadver or "")
    if match and int(match.group(1)) >= 1021:
        return "utf-8", None
    page = (codepage or "").strip().upper().replace("-", "_")
    if page in ("", "UNDEFINED", "ASCII", "ANSI_0"):
        return "cp1252", None
    candidates = []
    number = re.match(r"^(?:ANSI|DOS|CP|WINDOWS|IBM)_?(\d+)$", page)
    if number:
        candidates.append("cp" + number.group(1))
    aliases = {"MAC_ROMAN": "mac_roman", "MACINTOSH": "mac_roman", "ANSI_1361": "johab", "BIG5": "big5",
               "GB2312": "gb2312", "KSC5601": "euc_kr", "SHIFT_JIS": "shift_jis", "UTF8": "utf-8", "UTF_8": "utf-8"}
    if page in aliases:
        candidates.append(aliases[page])
    candidates.append(page.lower())
    for name in candidates:
        try:
            return codecs.lookup(name).name, None
        except LookupError:
            continue
    return "cp1252", f"unknown $DWGCODEPAGE {codepage!r}: text read as cp1252"


def _header_variables(data: bytes) -> dict[str, str]:
    """$ACADVER, $DWGCODEPAGE, $INSUNITS from the HEADER section, read before decoding.

    The header is ASCII, so latin-1 (which never fails) gives its exact text.
    """
    end = data.find(b"ENDSEC")
    head = data[: end if end >= 0 else min(len(data), 1 << 20)]
    lines = head.decode("latin-1").replace("\r\n", "\n").split("\n")
    wanted = {"$ACADVER": None, "$DWGCODEPAGE": None, "$INSUNITS": None}
    found: dict[str, str] = {}
    for k in range(0, len(lines) - 3, 2):
        if lines[k].strip() == "9":
            name = lines[k + 1].strip()
            if name in wanted and name not in found:
                found[name] = lines[k + 3].strip()
                found[name + ":line"] = str(k + 4)
    return found


class _CodeTable(dict):
    """Raw group-code text -> int, filled on first sight (a file has few distinct spellings)."""

    def __missing__(self, key: str) -> int:
        try:
            code = int(key)
        except ValueError:
            raise _BadCode(key) from None
        if not -5 <= code <= 1071 or "_" in key or not key.isascii():
            raise _BadCode(key)
        self[key] = code
        return code


class _BadCode(Exception):
    pass


@dataclass
class Tags:
    """The file as parallel lists: `codes[i]` (int) and `values[i]` (str) of pair i.

    Pair i sits on lines 2i+1 (code) and 2i+2 (value), 1-based.
    """

    codes: list
    values: list
    zeros: list  # pair indices whose code is 0, in order
    code_array: np.ndarray  # codes as int16, for the vectorised entity pass
    zero_array: np.ndarray
    acadver: str
    codepage: str
    insunits: str
    insunits_line: int | None
    encoding: str
    has_eof: bool
    warnings: list
    names: list | None = None  # value of each `0` pair (the entity type, raw), as zeros
    buf: np.ndarray | None = None  # the fast path's bytes, for bulk number parsing
    word_view: np.ndarray | None = None
    value_starts: np.ndarray | None = None  # byte bounds of the value line of each pair
    value_ends: np.ndarray | None = None

    def __post_init__(self):
        if self.names is None:
            values = self.values
            self.names = [values[i] for i in self.zeros]


class Lines:
    """The value lines as a read-only sequence of str, cut from the file on access: it is
    never split into millions of small strings. `text` is the str of an ASCII file (byte
    and character offsets agree), or the bytes of a file in `encoding`, decoded line by line."""

    __slots__ = ("text", "starts", "ends", "encoding")

    def __init__(self, text, starts: np.ndarray, ends: np.ndarray, encoding: str | None = None):
        self.text, self.starts, self.ends, self.encoding = text, starts, ends, encoding

    def __len__(self):
        return len(self.starts)

    def cut(self, a: int, b: int) -> str:
        if self.encoding is None:
            return self.text[a:b]
        return self.text[a:b].decode(self.encoding)

    def _cut_all(self, starts: np.ndarray, ends: np.ndarray) -> list:
        text = self.text
        if self.encoding is None:
            return [text[a:b] for a, b in zip(starts.tolist(), ends.tolist())]
        encoding = self.encoding
        return [text[a:b].decode(encoding) for a, b in zip(starts.tolist(), ends.tolist())]

    def __getitem__(self, index):
        if index.__class__ is slice:
            return self._cut_all(self.starts[index], self.ends[index])
        return self.cut(int(self.starts[index]), int(self.ends[index]))

    def take(self, positions) -> list:
        return self._cut_all(self.starts[positions], self.ends[positions])

    def take_interned(self, positions, word_view) -> list:
        """Like `take`, one str per distinct line (for values that repeat: layers, flags)."""
        return scan.intern_lines(word_view, self.cut, self.starts[positions], self.ends[positions])


class Codes:
    """The group codes as a read-only sequence of int over their int16 array (slices are lists)."""

    __slots__ = ("array",)

    def __init__(self, array: np.ndarray):
        self.array = array

    def __len__(self):
        return len(self.array)

    def __getitem__(self, index):
        if index.__class__ is slice:
            return self.array[index].tolist()
        return int(self.array[index])


def take(values, positions, word_view=None) -> list:
    """values[p] for each p of the integer array `positions`, as a list (interned when a
    `word_view` of the bytes is given: for values that repeat)."""
    if isinstance(values, Lines):
        if word_view is not None:
            return values.take_interned(positions, word_view)
        return values.take(positions)
    if len(positions) == 0:
        return []
    if len(positions) == 1:
        return [values[int(positions[0])]]
    return list(itemgetter(*positions.tolist())(values))


# codecs that decode every ASCII byte as ASCII, statelessly: an ASCII file reads the same in all
_ASCII_CODECS = {"utf-8", "cp1250", "cp1251", "cp1252", "cp1253", "cp1254", "cp1255", "cp1256", "cp1257", "cp1258",
                 "cp874", "cp932", "cp936", "cp949", "cp950", "shift_jis", "gb2312", "big5", "euc_kr", "johab",
                 "mac-roman", "mac_roman", "cp437", "cp850", "cp852", "cp866", "iso8859-1", "latin-1", "gbk"}
_ASCII = bytes(range(128))


def _ascii_compatible(encoding: str) -> bool:
    try:
        return encoding in _ASCII_CODECS and _ASCII.decode(encoding) == _ASCII.decode("ascii")
    except (LookupError, UnicodeDecodeError):
        return False


def _fast_tags(data: bytes, header: dict, acadver, codepage, encoding, warnings):
    """The pairs found with numpy on the bytes, or None when the file is not plain (bytes
    that do not decode, no 0/EOF near its end, a bad group code, ...): the text path then
    decides, with its exact messages. `encoding` must be one of _ASCII_CODECS, in which a
    newline byte is always a newline, so each line decodes on its own to its part of the text."""
    if len(data) < scan.MIN_BYTES:
        return None  # too short for the word gathers: the text path reads it
    if data.isascii():
        text, line_encoding = data.decode("ascii"), None
    else:
        try:
            data.decode(encoding)
        except UnicodeDecodeError:
            return None  # the text path replaces the bad bytes and says where
        text, line_encoding = data, encoding
    buf = np.frombuffer(data, dtype=np.uint8)
    starts, ends = scan.line_bounds(buf, b"\r" in data)
    lines = Lines(text, starts, ends, line_encoding)
    count = len(starts)
    end_line = None
    for k in range(count - 1, max(0, count - 64), -1):
        if k % 2 == 1 and lines[k].strip() == "EOF" and lines[k - 1].strip() == "0":
            end_line = k + 1
            break
    if end_line is None:
        return None
    word_view = scan.words(data)
    code_starts, code_ends = starts[0:end_line:2], ends[0:end_line:2]
    keys, ok = scan.short_keys(word_view, code_starts, code_ends)
    slots, table, others = scan.distinct_keys(keys, ok)
    codes_by_slot = np.zeros(len(table), dtype=np.int16)
    spellings = _CodeTable()
    try:
        for slot in np.flatnonzero(table).tolist():
            codes_by_slot[slot] = spellings[scan.key_text(int(table[slot]))]
        code_array = codes_by_slot[slots]
        if len(others):
            code_array[others] = [spellings[lines.cut(a, b)] for a, b in
                                  zip(code_starts[others].tolist(), code_ends[others].tolist())]
    except (_BadCode, UnicodeDecodeError):
        return None
    value_starts, value_ends = starts[1:end_line:2], ends[1:end_line:2]
    values = Lines(text, value_starts, value_ends, line_encoding)
    zeros = np.flatnonzero(code_array == 0)
    names = values.take_interned(zeros, word_view)
    return Tags(Codes(code_array), values, zeros.tolist(), code_array, zeros, acadver, codepage,
                header.get("$INSUNITS", ""),
                int(header["$INSUNITS:line"]) if "$INSUNITS:line" in header else None,
                encoding, True, warnings, names, buf, word_view, value_starts, value_ends)


def load_tags(data: bytes, file: str) -> Tags:
    """Split DXF bytes into pairs up to `0/EOF`; raise InputError for what is not ASCII DXF."""
    if data.startswith(BINARY_SENTINEL):
        raise InputError("binary DXF is not supported", file=file, line=1,
                         hint="save the drawing as ASCII DXF")
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8):]
    if not data or data.isspace():
        raise InputError("the file is empty", file=file, hint="export the drawing as DXF again")
    nul = data.find(b"\x00", 0, 4096)
    if nul >= 0:
        raise InputError("the file holds binary data, not ASCII DXF text", file=file,
                         line=data.count(b"\n", 0, nul) + 1, hint="save the drawing as ASCII DXF")
    header = _header_variables(data)
    warnings: list[str] = []
    acadver = header.get("$ACADVER", "")
    codepage = header.get("$DWGCODEPAGE", "")
    encoding, warning = codec_for(acadver, codepage)
    if warning:
        warnings.append(WarningRecord(warning, file, None, None, "dxf"))
    if _ascii_compatible(encoding):
        fast = _fast_tags(data, header, acadver, codepage, encoding, warnings)
        if fast is not None:
            return fast
    try:
        text = data.decode(encoding)
    except UnicodeDecodeError as error:
        bad_line = data.count(b"\n", 0, error.start) + 1
        warnings.append(WarningRecord(f"bytes that are not valid {encoding} were replaced by U+FFFD", file, bad_line,
                                      None, "dxf"))
        text = data.decode(encoding, errors="replace")
    if "\r" in text:
        text = text.replace("\r\n", "\n")
    lines = text.split("\n")

    # stop at 0/EOF; what follows (Ctrl-Z, garbage) is never looked at
    has_eof = False
    odd_tail = None
    # EOF is nearly always among the last lines: look there before scanning the whole file
    for k in range(len(lines) - 1, max(0, len(lines) - 64), -1):
        if k % 2 == 1 and lines[k].strip() == "EOF" and lines[k - 1].strip() == "0":
            del lines[k + 1:]
            has_eof = True
            break
    start = len(lines) if has_eof else 1
    while not has_eof:
        try:
            k = lines.index("EOF", start)
        except ValueError:
            break
        if k % 2 == 1 and lines[k - 1].strip() == "0":
            del lines[k + 1:]
            has_eof = True
            break
        start = k + 1
    if not has_eof:
        for k in range(1, len(lines), 2):
            if lines[k].strip() == "EOF" and lines[k - 1].strip() == "0":
                del lines[k + 1:]
                has_eof = True
                break
    if not has_eof:
        while lines and not lines[-1].strip():
            lines.pop()
        if len(lines) % 2:
            # report a misplaced line (non-integer group code) before the missing last value
            odd_tail = (len(lines), lines.pop().strip())
        else:
            warnings.append(WarningRecord("no 0/EOF record: the file may be truncated", file, len(lines), None, "dxf"))

    table = _CodeTable()
    values = lines[1::2]
    try:
        code_array = np.fromiter(map(table.__getitem__, itertools.islice(lines, 0, None, 2)),
                                 dtype=np.int16, count=len(values))
    except _BadCode as bad:
        index = lines[0::2].index(bad.args[0])
        raise InputError(f"expected a group code (an integer) but found {bad.args[0].strip()[:40]!r}",
                         file=file, line=2 * index + 1,
                         hint="the file is damaged or not a DXF file: export it again") from None
    if odd_tail is not None:
        raise InputError(f"group code {odd_tail[1][:40]!r} has no value: the file is truncated",
                         file=file, line=odd_tail[0], hint="export the drawing as DXF again")
    codes = code_array.tolist()
    zeros = np.flatnonzero(code_array == 0)
    return Tags(codes, values, zeros.tolist(), code_array, zeros, acadver, codepage, header.get("$INSUNITS", ""),
                int(header["$INSUNITS:line"]) if "$INSUNITS:line" in header else None,
                encoding, has_eof, warnings)


def units_of(tags: Tags, file: str) -> tuple[str, float, str | None]:
    """(unit name, mm per drawing unit, warning or None) from $INSUNITS."""
    raw = tags.insunits
    if raw == "":
        return "unitless", 1.0, "no $INSUNITS in the header: the drawing is unitless, read as millimetres"
    try:
        code = int(raw)
        if "_" in raw or not raw.isascii():
            raise ValueError(raw)
    except ValueError:
        raise InputError(f"$INSUNITS {raw!r} is not an integer", file=file, line=tags.insunits_line,
                         hint="set the drawing units and export again") from None
    if code == 0:
        return "unitless", 1.0, "$INSUNITS is 0 (unitless): the drawing is read as millimetres"
    if code not in INSUNITS:
        return "unitless", 1.0, f"$INSUNITS {code} is not a known unit: the drawing is read as millimetres"
    name, factor = INSUNITS[code]
    return name, factor, None
