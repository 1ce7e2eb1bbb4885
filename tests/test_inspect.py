"""`cad2robot inspect`: the documented JSON form, the table, and exit status 2 on bad input."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import trimesh

from cad2robot.cli import main
from support import SAMPLES
from support.dxfwriter import DxfWriter

SEGMENT_KEYS = {"kind", "layer", "label", "primitive", "points_mm", "length_mm", "reversed", "source"}
LABEL_KEYS = {"type", "current_a", "voltage_v", "wire_feed", "speed_mm_s", "zone_mm"}
SOURCE_KEYS = {"file", "entity", "handle", "line", "block_path"}


def run(capsys, *argv):
    status = main(["inspect", *map(str, argv)])
    out, err = capsys.readouterr()
    return status, out, err


def weld_only_glb(path, label="WELD 0 150.0 21.3 10 0"):
    scene = trimesh.Scene()
    points = np.array([[0.0625, 0.125, 0.015625], [0.25, 0.125, 0.015625]])  # exact in glTF's float32
    scene.add_geometry(trimesh.load_path(points), geom_name=label, node_name="seam")
    scene.export(path)
    return path


def test_json_of_the_book_example(capsys):
    status, out, err = run(capsys, SAMPLES / "book_linear_weld.dxf", "--json")
    assert status == 0 and err == ""
    doc = json.loads(out)
    assert set(doc) == {"file", "units", "drawing_units", "paths", "workpiece", "skipped", "warnings"}
    assert doc["units"] == "mm" and doc["drawing_units"] == "mm" and doc["skipped"] == {} and doc["warnings"] == []
    (path,) = doc["paths"]
    assert path["has_approach"] is True and path["has_escape"] is True
    segments = path["segments"]
    assert [s["kind"] for s in segments] == ["approach", "weld", "escape"]
    assert [s["points_mm"] for s in segments] == [
        [[50, 100, 60], [50, 100, 10]],
        [[50, 100, 10], [250, 100, 10]],
        [[250, 100, 10], [250, 100, 60]],
    ]
    for segment in segments:
        assert set(segment) == SEGMENT_KEYS
        assert set(segment["label"]) == LABEL_KEYS and set(segment["source"]) == SOURCE_KEYS
        assert segment["source"]["entity"] == "LINE" and segment["source"]["file"].endswith("book_linear_weld.dxf")
        assert segment["primitive"]["type"] == "line"
    assert segments[1]["label"] == {"type": 0, "current_a": 150.0, "voltage_v": 21.3, "wire_feed": None,
                                    "speed_mm_s": 10.0, "zone_mm": 0.0}
    assert segments[2]["label"]["speed_mm_s"] == 100.0 and segments[2]["label"]["zone_mm"] == 50.0
    assert segments[1]["layer"] == "WELD 0 150.0 21.3 10 0" and segments[1]["length_mm"] == 200.0
    assert segments[0]["primitive"] == {"type": "line", "start_mm": [50, 100, 60], "end_mm": [50, 100, 10]}
    line = segments[1]["source"]["line"]
    text = (SAMPLES / "book_linear_weld.dxf").read_text(encoding="cp1252").split("\n")
    assert text[line - 1 : line + 1] == ["  0", "LINE"] and text[line + 2] == segments[1]["source"]["handle"]
    assert doc["workpiece"] == {
        "layers": {"PLATE": {"entities": 12, "length_mm": 2040.0, "faces": 10},
                   "TABLE": {"entities": 4, "length_mm": 1500.0, "faces": 2}},
        "faces": 12,
    }


def test_json_arcs_are_exact_rounded_and_stable(capsys):
    status, first, _ = run(capsys, SAMPLES / "tilted_arc_seam.dxf", "--json")
    _, second, _ = run(capsys, SAMPLES / "tilted_arc_seam.dxf", "--json")
    assert status == 0 and first == second
    assert not re.search(r"\d\.\d{7,}", first)  # 6 decimals at most
    assert "-0.0," not in first and "-0.0]" not in first
    arc = json.loads(first)["paths"][0]["segments"][2]
    assert arc["reversed"] is True
    primitive = arc["primitive"]
    assert primitive["type"] == "arc" and primitive["radius_mm"] == 50.0 and primitive["sweep_deg"] == 180.0
    assert primitive["center_mm"] == [200.0, 86.60254, 50.0]
    assert primitive["normal"] == [0.0, 0.5, -0.866025]  # reversed: clockwise about the plate normal
    assert primitive["start_mm"] == [150.0, 86.60254, 50.0] and primitive["end_mm"] == [250.0, 86.60254, 50.0]
    assert arc["points_mm"][0] == primitive["start_mm"] and arc["points_mm"][-1] == primitive["end_mm"]


def test_table_of_the_box_frame(capsys):
    status, out, _ = run(capsys, SAMPLES / "box_frame_fillets.dxf")
    assert status == 0
    lines = out.splitlines()
    assert lines[0].endswith("4 path(s), 13 segment(s), drawing units mm")
    assert lines[1].split() == ["path", "seg", "kind", "layer", "length", "mm", "speed", "mm/s", "zone", "mm",
                                "current", "A", "voltage", "V", "wire", "m/min"]
    row = lines[2 + 4].split()  # path 2, segment 2: the weld drawn backwards; its label gives no wire feed
    assert row[:3] == ["2", "2", "weld"] and row[-6:] == ["180.000", "8.0", "0.0", "180.0", "22.5", "-"]
    assert "no approach" not in out and "warning" not in out


def test_missing_approach_and_escape_are_marked(tmp_path, capsys):
    status, out, _ = run(capsys, weld_only_glb(tmp_path / "seam.glb"))
    assert status == 0
    assert "path 1: no approach and no escape" in out
    assert "warning" not in out
    status, out, _ = run(capsys, tmp_path / "seam.glb", "--json")
    path = json.loads(out)["paths"][0]
    assert path["has_approach"] is False and path["has_escape"] is False
    assert path["segments"][0]["points_mm"] == [[62.5, 125.0, 15.625], [250.0, 125.0, 15.625]]


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda d: d / "part.igs", ["unknown file type '.igs'"]),
        (lambda d: weld_only_glb(d / "bad.glb", "WELD 0 150 21.3 0 0"), ["layer 'WELD 0 150 21.3 0 0'", "speed"]),
        (lambda d: d / "missing.dxf", ["no such file"]),
    ],
)
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, make, words):
    status, out, err = run(capsys, make(tmp_path))
    assert status == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("cad2robot inspect: error: ")
    assert "Traceback" not in err
    for word in words:
        assert word in err


@pytest.mark.parametrize(
    "layers, words",
    [
        (["WELD_0_150_0_21_3_10_0"], ["R12", "R2000", ":"]),
        (["WELD 0 150 21.3 10 0", "WELD 0 150 21.3 10 0", "WELD 1 0 0 100 0"], ["3 path ends meet", "line"]),
    ],
)
def test_bad_dxf_exits_2_naming_file_line_and_layer(tmp_path, capsys, layers, words):
    dxf = DxfWriter("mm")
    ends = [((0, 0, 0), (100, 0, 0)), ((100, 0, 0), (200, 0, 0)), ((100, 0, 0), (100, 50, 50))]
    for layer, (a, b) in zip(layers, ends):
        dxf.line(layer, a, b, tag=layer + str(a))
    dxf.write(tmp_path / "bad.dxf")
    status, out, err = run(capsys, tmp_path / "bad.dxf")
    assert status == 2 and err.count("\n") == 1
    first_line = dxf.lines[layers[0] + str(ends[0][0])]
    assert f"bad.dxf:{first_line}, layer {layers[0]!r}" in err
    for word in words:
        assert word in err


def test_documented_example_matches_the_real_output(capsys, monkeypatch):
    monkeypatch.chdir(SAMPLES.parent)
    doc_text = (Path(__file__).resolve().parents[1] / "docs" / "ir.md").read_text(encoding="utf-8")
    example = json.loads(doc_text.split("```json\n", 1)[1].split("```", 1)[0])
    _, out, _ = run(capsys, "samples/book_linear_weld.dxf", "--json")
    real = json.loads(out)
    assert set(example) == set(real)
    assert example["paths"][0]["segments"][0] == real["paths"][0]["segments"][0]
    assert set(example["paths"][0]) == set(real["paths"][0])
    assert example["workpiece"]["layers"]["PLATE"] == real["workpiece"]["layers"]["PLATE"]


def test_the_wire_feed_column_and_one_summary_for_many_paths_without_approaches(tmp_path, capsys):
    dxf = DxfWriter()
    weld = dxf.layer("WELD 0 160 22 7.5 8 0")
    for k in range(5):
        dxf.line(weld, (50.0, 20.0 * k, 0.0), (150.0, 20.0 * k, 0.0))
    drawing = tmp_path / "many.dxf"
    drawing.write_text(dxf.text(), encoding="ascii")
    status, out, _ = run(capsys, drawing)
    assert status == 0
    rows = [line.split() for line in out.splitlines()[2:7]]
    assert all(row[-1] == "7.50" and row[-3] == "160.0" for row in rows)
    assert "5 paths have no drawn approach or escape" in out and "--verbose" in out
    assert "path 3: no approach" not in out
    status, out, _ = run(capsys, drawing, "--verbose")
    assert [f"path {k}: no approach and no escape" in out for k in range(1, 6)] == [True] * 5
