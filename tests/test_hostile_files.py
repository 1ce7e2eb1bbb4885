"""Limits against hostile files (issue 12, item 2): each is a located InputError, and each has a
flag of the shared reader options (and a `cad2robot.load` keyword) that raises it.

Block trees are counted on the block graph before anything is placed: the tests prove it by
counting placements (`_Reader.expand` calls), not by timing.
"""

from __future__ import annotations

import pytest

import cad2robot
from cad2robot.cli import main
from importers.dxf import reader as dxf_reader
from importers.errors import InputError
from importers.limits import DEFAULT_LIMITS, LIMIT_OPTIONS
from support.dxfwriter import DxfWriter

WELD = "WELD 0 150 21.3 10 0"


def doubling_tree(levels: int, *, leaf_layer: str = "PLATE", spread: bool = True) -> DxfWriter:
    """B0 holds one LINE; block Bk inserts B(k-1) twice; model space inserts the top block once.
    A 2^levels explosion in a file of a few kB (`spread`: the two copies side by side)."""
    dxf = DxfWriter("mm")
    dxf.block("B0")
    dxf.line(leaf_layer, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0))
    dxf.end_block()
    for k in range(1, levels + 1):
        dxf.block(f"B{k}")
        dxf.insert("0", f"B{k - 1}", (0.0, 0.0, 0.0))
        dxf.insert("0", f"B{k - 1}", (0.0, float(k) if spread else 0.0, 0.0))
        dxf.end_block()
    dxf.insert("0", f"B{levels}", (0.0, 0.0, 0.0), tag="top")
    dxf.line(WELD, (0.0, -10.0, 0.0), (100.0, -10.0, 0.0))
    return dxf


@pytest.fixture
def placements(monkeypatch):
    """How many INSERT placements the reader made (calls of _Reader.expand)."""
    calls = []
    original = dxf_reader._Reader.expand

    def counting(self, *args):
        calls.append(args[0][0])
        return original(self, *args)

    monkeypatch.setattr(dxf_reader._Reader, "expand", counting)
    return calls


def test_every_limit_has_a_flag_and_a_load_keyword():
    from cad2robot.cli import build_parser

    parser, _ = build_parser()
    for command in ("inspect", "check", "compile", "preview"):
        sub = parser._subparsers._group_actions[0].choices[command]
        flags = {flag for action in sub._actions for flag in action.option_strings}
        assert {flag for flag, _ in LIMIT_OPTIONS.values()} | {"--strict"} <= flags, command


@pytest.mark.parametrize("levels", [13, 20, 30])
def test_an_exponential_block_tree_is_refused_before_anything_is_placed(tmp_path, placements, levels):
    path = tmp_path / "bomb.dxf"
    dxf = doubling_tree(levels)
    dxf.write(path)
    assert path.stat().st_size < 800 * (levels + 5)  # a few kB that would expand to 2^levels entities
    with pytest.raises(InputError) as caught:
        cad2robot.load(path)
    error = caught.value
    # at the INSERT whose copies pass the limit, inside the blocks that insert it
    assert error.file == str(path) and path.read_text().splitlines()[error.line] == "INSERT"
    chain = " -> ".join(f"B{k}" for k in range(12, levels + 1))
    assert f"the INSERTs of block 'B11' in block {chain} make more than {DEFAULT_LIMITS.max_inserts} block " \
           "placements" in str(error)
    assert "--max-inserts" in str(error)
    assert placements == []  # refused from the block graph alone


def test_the_insert_limit_is_raised_by_its_flag_and_keyword(tmp_path, capsys):
    path = tmp_path / "tree.dxf"
    doubling_tree(13).write(path)  # 2 * 8191 placements... of 1 LINE each
    assert main(["inspect", str(path)]) == 2
    assert "--max-inserts" in capsys.readouterr().err
    assert main(["inspect", str(path), "--max-inserts", "20000"]) == 0
    out = capsys.readouterr().out
    assert "PLATE: 8192 entities" in out  # every copy of the leaf is there
    program = cad2robot.load(path, max_inserts=20_000)
    assert program.workpiece.layers["PLATE"].entities == 2**13


def test_the_entity_limit_counts_after_expansion(tmp_path, placements):
    path = tmp_path / "tree.dxf"
    dxf = doubling_tree(10)  # 1023 placements, 1024 leaf LINEs + the weld
    dxf.write(path)
    with pytest.raises(InputError) as caught:
        cad2robot.load(path, max_entities=1000)
    assert "expand to more than 1000 entities" in str(caught.value) and "--max-entities" in str(caught.value)
    assert placements == []
    assert cad2robot.load(path, max_entities=1025).workpiece.layers["PLATE"].entities == 1024
    plain = DxfWriter("mm")
    for k in range(5):
        plain.line("PLATE", (0.0, k, 0.0), (1.0, k, 0.0), tag=f"line {k}")
    plain.write(path)
    with pytest.raises(InputError, match="the drawing has more than 3 entities") as caught:
        cad2robot.load(path, max_entities=3)
    assert caught.value.line == plain.lines["line 3"]


def test_the_depth_limit_and_a_cycle_are_located(tmp_path, placements):
    path = tmp_path / "deep.dxf"
    dxf = doubling_tree(6)
    dxf.write(path)
    with pytest.raises(InputError) as caught:
        cad2robot.load(path, max_block_depth=5)
    text = str(caught.value)
    assert "nested deeper than 5 levels (B6 -> B5 -> B4 -> B3 -> B2 -> B1)" in text and "--max-block-depth" in text
    assert placements == []
    assert cad2robot.load(path, max_block_depth=7).workpiece.layers["PLATE"].entities == 64

    placements.clear()
    cyclic = DxfWriter("mm")
    for name, inner in (("A", "B"), ("B", "C"), ("C", "A")):
        cyclic.block(name)
        cyclic.insert("0", inner, (1.0, 0.0, 0.0))
        cyclic.insert("0", inner, (0.0, 1.0, 0.0))
        cyclic.end_block()
    cyclic.insert("0", "A", (0.0, 0.0, 0.0), tag="top")
    cyclic.write(path)
    with pytest.raises(InputError) as caught:
        cad2robot.load(path)
    assert "block 'A' inserts itself (A -> B -> C -> A)" in str(caught.value)
    assert caught.value.line is not None and placements == []


def test_coincident_copies_of_a_weld_are_refused_without_comparing_every_pair(tmp_path):
    # 2048 copies of one weld LINE in one place: once a quadratic pair search in the chaining
    path = tmp_path / "stack.dxf"
    doubling_tree(11, leaf_layer=WELD, spread=False).write(path)
    with pytest.raises(InputError) as caught:
        cad2robot.load(path)
    assert "path ends meet" in str(caught.value) and caught.value.layer == WELD


def test_coordinates_beyond_the_limit_are_refused_and_the_flag_raises_it(tmp_path, capsys):
    far = DxfWriter("m")  # 20 km from the origin once in mm
    far.line("PLATE", (0.0, 0.0, 0.0), (20_000.0, 0.0, 0.0), tag="far")
    far.line(WELD, (0.0, 0.0, 0.0), (0.1, 0.0, 0.0))
    path = tmp_path / "far.dxf"
    far.write(path)
    with pytest.raises(InputError) as caught:
        cad2robot.load(path)
    error = caught.value
    assert (error.line, error.layer) == (far.lines["far"], "PLATE")
    assert "reaches 2e+07 mm from the origin, beyond the limit of 1e+07 mm" in str(error)
    assert "--max-coordinate-mm" in str(error)
    assert cad2robot.load(path, max_coordinate_mm=3e7).workpiece.layers["PLATE"].length_m == pytest.approx(20_000.0)
    assert main(["inspect", str(path), "--max-coordinate-mm", "3e7"]) == 0

    faces = DxfWriter("mm")
    faces.face("TABLE", [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 2e7, 0.0)])
    faces.line(WELD, (0.0, 0.0, 0.0), (10.0, 0.0, 0.0))
    faces.write(path)
    with pytest.raises(InputError, match="a 3DFACE reaches 2e\\+07 mm from the origin") as caught:
        cad2robot.load(path)
    assert caught.value.layer == "TABLE"


def test_an_arc_beyond_the_limit_is_refused_before_it_is_flattened(tmp_path, monkeypatch):
    from cad2robot.core import curves

    flattened = []
    original = curves.Arc.flatten
    monkeypatch.setattr(curves.Arc, "flatten", lambda self, tol: flattened.append(self) or original(self, tol))
    dxf = DxfWriter("mm")
    dxf.arc("PLATE", (0.0, 0.0, 0.0), 5e9, 0.0, 90.0)  # at 0.01 mm chords, about 10^6 points
    dxf.line(WELD, (0.0, 0.0, 0.0), (10.0, 0.0, 0.0))
    path = tmp_path / "arc.dxf"
    dxf.write(path)
    with pytest.raises(InputError, match="the ARC reaches 5e\\+09 mm"):
        cad2robot.load(path)
    assert flattened == []


def test_the_file_size_limit(tmp_path, capsys):
    path = tmp_path / "big.dxf"
    dxf = DxfWriter("mm")
    for k in range(400):
        dxf.line("PLATE", (0.0, k, 0.0), (1.0, k, 0.0))
    dxf.line(WELD, (0.0, -10.0, 0.0), (100.0, -10.0, 0.0))
    dxf.write(path)
    size_mb = path.stat().st_size / 1e6
    with pytest.raises(InputError) as caught:
        cad2robot.load(path, max_file_mb=size_mb / 2)
    assert f"the file is {size_mb:.3g} MB, more than the limit" in str(caught.value)
    assert caught.value.file == str(path) and "--max-file-mb" in str(caught.value)
    assert main(["inspect", str(path), "--max-file-mb", str(size_mb / 2)]) == 2
    assert main(["inspect", str(path), "--max-file-mb", str(size_mb * 2)]) == 0


@pytest.mark.parametrize("flag, value, says", [
    ("--max-inserts", "0", "--max-inserts 0 (block placements by INSERT/MINSERT) is not a positive whole number"),
    ("--max-coordinate-mm", "-1", "--max-coordinate-mm -1.0 (largest |coordinate| in mm) is not a positive number"),
    ("--max-file-mb", "nan", "--max-file-mb nan (file size in MB) is not a positive number"),
])
def test_a_bad_limit_value_blames_the_flag(tmp_path, capsys, samples_dir, flag, value, says):
    assert main(["inspect", str(samples_dir / "book_linear_weld.dxf"), flag, value]) == 2
    assert says in capsys.readouterr().err
