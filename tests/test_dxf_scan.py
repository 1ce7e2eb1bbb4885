"""The bytes-level fast path of the DXF reader gives exactly what the text path gives.

Bulk decimals bit for bit equal to float(), line bounds equal to split, same curves and errors.
"""

from __future__ import annotations

import random
import struct
from pathlib import Path

import numpy as np
import pytest

from importers.dxf import read_dxf, scan
from importers.dxf import tags as dxf_tags
from importers.errors import InputError

from support.dxftext import LINE, dxf, mm_header, pairs, random_entity

EDGE = ["0", "-0", "0.0", "-0.0", ".5", "5.", "-.5", "-5.", "1e-31", "1E5", " 1.5", "1.5 ", "+1", "1,5", "1.2.3",
        "--1", "-", ".", "", "9007199254740992", "9007199254740993", "900719925474099.3", "0.9007199254740993",
        "123456789012345678", "1234567890123456789", "12345678901234567890", "0.1", "0.2", "0.3",
        "1.7976931348623157", "00000000000000000001", "0000000000000000.1", "1234567890123456.7",
        "1.234567890123456", "0.0000000000000001", "0.00000000000000001", "99999999999999999", "4.35", "2.675",
        "1.005", "-1000.123456", "NaN", "inf", "1_0", "12a", "a12", "1 2", "\t1", "1.\x00", "-0.000000", "5e-324",
        "0.30000000000000004", "123456.7890123456789", "-" + "9" * 16, "1" * 24, "." + "1" * 23]


def _random_decimals(rng: random.Random, count: int) -> list[str]:
    out = []
    for _ in range(count):
        kind = rng.random()
        if kind < 0.25:
            out.append(f"{rng.uniform(-1e4, 1e4):.{rng.randint(0, 12)}f}")
        elif kind < 0.45:
            out.append(repr(rng.uniform(-1e6, 1e6)))
        elif kind < 0.55:
            out.append(repr(struct.unpack("d", struct.pack("Q", rng.getrandbits(64)))[0]))
        elif kind < 0.85:
            n, f = rng.randint(1, 20), rng.randint(0, 18)
            digits = "".join(rng.choice("0123456789") for _ in range(n))
            text = (digits[:n - f] + "." + digits[n - f:]) if f < n else "." + digits
            out.append(rng.choice(("", "-")) + text)
        else:
            out.append("".join(rng.choice("0123456789.-+e ") for _ in range(rng.randint(0, 9))))
    return out


def _parse(strings):
    data = b"x" * 40 + b"\n" + b"\n".join(s.encode("latin-1") for s in strings) + b"\n" + b"y" * 40
    buf = np.frombuffer(data, np.uint8)
    starts, ends = scan.line_bounds(buf, False)
    return scan.parse_decimals(buf, scan.words(data), starts[1:-1], ends[1:-1])


def test_bulk_decimals_are_float_bit_for_bit():
    strings = EDGE + _random_decimals(random.Random(11), 60_000)
    values, exact = _parse(strings)
    assert exact.sum() > 20_000  # the fast path really is taken
    for text, value, is_exact in zip(strings, values.tolist(), exact.tolist()):
        if is_exact:
            assert struct.pack("d", value) == struct.pack("d", float(text)), text


def test_bulk_decimals_take_only_plain_decimals():
    values, exact = _parse(EDGE)
    taken = {text for text, is_exact in zip(EDGE, exact.tolist()) if is_exact}
    for text in ("0", "-0", ".5", "5.", "-.5", "4.35", "9007199254740992", "0000000000000000.1", "-0.000000"):
        assert text in taken
    # exponents, spaces, signs other than a leading '-', commas, text and mantissas above 2^53
    for text in ("1e-31", "1E5", " 1.5", "1.5 ", "+1", "1,5", "1.2.3", "--1", "-", ".", "", "NaN", "inf", "1_0",
                 "\t1", "9007199254740993", "0.9007199254740993", "1" * 24, "." + "1" * 23, "5e-324"):
        assert text not in taken
    assert struct.pack("d", values[EDGE.index("-0")]) == struct.pack("d", -0.0)


def test_bulk_decimals_leave_lines_at_the_edges_of_a_buffer_to_float():
    for data in (b"1.5\n2", b"0\n1.25\n" + b"7" * 70):
        buf = np.frombuffer(data, np.uint8)
        starts, ends = scan.line_bounds(buf, False)
        values, exact = scan.parse_decimals(buf, scan.words(data), starts, ends)
        assert not exact[0] and not exact[-1]
        assert all(v == float(data[a:b]) for v, x, a, b in zip(values, exact, starts, ends) if x)


def test_line_bounds_match_text_split():
    rng = random.Random(5)
    for _ in range(200):
        data = bytes(rng.choice(b"ab\r\n ") for _ in range(rng.randint(0, 40)))
        starts, ends = scan.line_bounds(np.frombuffer(data, np.uint8), b"\r" in data)
        text = data.decode("ascii")
        assert [text[a:b] for a, b in zip(starts.tolist(), ends.tolist())] == text.replace("\r\n", "\n").split("\n")


def test_interned_lines_equal_slices():
    rng = random.Random(9)
    lines = [rng.choice(["0", "LINE", "WELD 0 150.0 21.3 10 0", "x" * 31, "y" * 32, "z" * 33, "", " 8 ", "A" * 9])
             for _ in range(3000)]
    data = "\n".join(lines + ["pad" * 20]).encode()
    starts, ends = scan.line_bounds(np.frombuffer(data, np.uint8), False)
    text = data.decode()
    assert scan.intern_lines(scan.words(data), lambda a, b: text[a:b], starts[:-1], ends[:-1]) == lines


def _text_path(monkeypatch):
    monkeypatch.setattr(dxf_tags, "_fast_tags", lambda *args: None)


def _signature(drawing):
    return ([(c.kind, c.layer, c.source, c.points_mm.tobytes()) for c in drawing.curves],
            drawing.units, drawing.warnings, drawing.skipped, drawing.layers, drawing.faces.tobytes())


BODY_EXTRAS = (
    LINE((0, 0, 0), ("1e2", " 2.5", "-.25"), "EXP")
    + LINE(("0.30000000000000004", "123456.7890123456789", "-0"), (1, 2, 3), "LONG")
    + pairs(0, "LINE", 5, "ABCDEF12345", 8, "handle longer than seven", 10, 0, 20, 0, 30, 0, 11, 1, 21, 1, 31, 1)
    + pairs(0, "CIRCLE", 8, "Ünïcode escape \\U+00E9", 10, 1, 20, 1, 30, 0, 40, "+2")
)


# (newline, $ACADVER, $DWGCODEPAGE, codec, extra layer name): ASCII, UTF-8 (AC1021 on) and code pages
FILES = [("\n", "AC1015", "ANSI_1252", "ascii", "plain"),
         ("\r\n", "AC1015", "ANSI_1252", "ascii", "plain"),
         ("\n", "AC1021", "ANSI_1252", "utf-8", "Schweißnaht Ü 焊缝"),
         ("\r\n", "AC1015", "ANSI_1252", "cp1252", "Schweißnaht Ä"),
         ("\n", "AC1015", "ANSI_1251", "cp1251", "сварной шов"),
         ("\n", "AC1015", "ANSI_932", "cp932", "溶接 ライン")]


@pytest.mark.parametrize("newline,version,codepage,codec,layer", FILES)
def test_fast_path_reads_what_the_text_path_reads(tmp_path, monkeypatch, newline, version, codepage, codec, layer):
    rng = random.Random(4)
    body = "".join(random_entity(rng, 0x100 + k) for k in range(300)) + BODY_EXTRAS.encode("ascii", "replace").decode()
    body += LINE((0, 0, 0), (5, 5, 5), layer) + pairs(0, "CIRCLE", 8, layer, 5, "ÄB", 10, 1, 20, 1, 30, 0, 40, 3)
    path = tmp_path / "mix.dxf"
    text = dxf(body, header=mm_header(version=version, codepage=codepage)).replace("\n", newline)
    path.write_bytes(text.encode(codec, "replace"))
    assert dxf_tags.load_tags(path.read_bytes(), str(path)).buf is not None  # the fast path is taken
    fast = read_dxf(path)
    _text_path(monkeypatch)
    assert dxf_tags.load_tags(path.read_bytes(), str(path)).buf is None
    slow = read_dxf(path)
    assert len(fast.curves) == 306
    assert _signature(fast) == _signature(slow)
    if codec != "ascii":
        assert layer in {c.layer for c in fast.curves}


def test_undecodable_bytes_take_the_text_path_and_its_warning(tmp_path, monkeypatch):
    rng = random.Random(6)
    body = "".join(random_entity(rng, 0x100 + k) for k in range(100))
    data = dxf(body + LINE((0, 0, 0), (1, 1, 1), "BAD"), header=mm_header()).encode("ascii")
    data = data.replace(b"\nBAD\n", b"\nB\x81D\n")  # 0x81 is not a cp1252 character
    path = tmp_path / "bad_bytes.dxf"
    path.write_bytes(data)
    assert dxf_tags.load_tags(data, str(path)).buf is None
    drawing = read_dxf(path)
    assert any("U+FFFD" in w.text for w in drawing.warnings) and "B\ufffdD" in {c.layer for c in drawing.curves}


BAD = {
    "decimal comma": LINE((0, 0, 0), ("1,5", 0, 0), "W"),
    "not a number": LINE((0, 0, 0), ("abc", 0, 0), "W"),
    "bad code": "  0\nLINE\n 8\nW\n1x\n5\n",
    "underscore": LINE((0, 0, 0), ("1_0", 0, 0), "W"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_fast_path_errors_equal_text_path_errors(tmp_path, monkeypatch, case):
    rng = random.Random(2)
    body = "".join(random_entity(rng, 0x100 + k) for k in range(100)) + BAD[case]
    path = tmp_path / "bad.dxf"
    path.write_text(dxf(body, header=mm_header()))
    with pytest.raises(InputError) as fast:
        read_dxf(path)
    _text_path(monkeypatch)
    with pytest.raises(InputError) as slow:
        read_dxf(path)
    assert str(fast.value) == str(slow.value) and fast.value.line == slow.value.line


CORPUS = Path(__file__).resolve().parents[2] / "shared" / "dxf-corpus"


def _fast_path_taken(path) -> bool:
    try:
        return dxf_tags.load_tags(path.read_bytes(), str(path)).buf is not None
    except InputError:
        return False


def _outcome(path):
    try:
        return _signature(read_dxf(path))
    except InputError as error:
        return ("InputError", str(error), error.line)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="../shared/dxf-corpus is absent")
def test_corpus_reads_the_same_on_both_paths(monkeypatch):
    files = sorted(CORPUS.glob("*.dxf"))
    fast = {path.name: _outcome(path) for path in files}
    taken = sum(map(_fast_path_taken, files))
    _text_path(monkeypatch)
    slow = {path.name: _outcome(path) for path in files}
    assert taken >= 10  # real files do go through the fast path
    assert fast == slow
