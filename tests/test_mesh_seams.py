"""Seams from 3D models: labelled OBJ / PLY lines, and fillet seams detected between touching parts.

The oracle is the samples' own geometry (samples/make_mesh_samples.py: boxes given by their corners)
and plain numpy on it: the lines where the web meets the base, the plates' normals, lengths by hand.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
import trimesh

import cad2robot
from cad2robot.cli import main
from cad2robot.core.errors import WarningCode
from importers.errors import InputError
from importers.ir import SegmentKind
from support import REPO

sys.path.insert(0, str(REPO / "samples"))
import make_mesh_samples as samples  # noqa: E402

LABEL = "WELD 0 180 22.5 8 0"
SAMPLES = REPO / "samples"


def mm(points_m) -> np.ndarray:
    return np.asarray(points_m, dtype=float) * 1000.0


def box_mesh(lo, hi, rotation=np.eye(3), offset=np.zeros(3)) -> trimesh.Trimesh:
    corners, triangles = samples.box(lo, hi)
    return trimesh.Trimesh(np.asarray(corners) @ rotation.T + offset, np.asarray(triangles), process=False)


def random_placement(seed: int):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    rotation = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return rotation, rng.uniform(-800.0, 800.0, 3)


def tjoint_lines() -> list[np.ndarray]:
    """The two lines where the sample's web meets its base, by hand from the boxes' corners (mm)."""
    (x0, y0, z0), (x1, y1, _) = samples.WEB
    return [np.array([[x0, y, z0], [x1, y, z0]]) for y in (y0, y1)]


# ---------------------------------------------------------------- labelled seams


def test_obj_labelled_lines_are_the_drawn_coordinates():
    program = cad2robot.load(SAMPLES / "tjoint_labelled.obj")
    (path,) = program.paths
    assert [s.kind for s in path.segments] == [SegmentKind.APPROACH, SegmentKind.WELD, SegmentKind.ESCAPE]
    approach, weld, escape = path.segments
    assert mm(weld.points_m) == pytest.approx(np.array([[20, 105, 10], [150, 105, 10], [280, 105, 10]]), abs=1e-9)
    assert mm(approach.start) == pytest.approx([20, 135, 40]) and mm(escape.end) == pytest.approx([280, 135, 40])
    assert weld.label.current_a == 180.0 and weld.label.speed_m_s == pytest.approx(0.008)
    assert weld.source.layer == LABEL and weld.source.entity.startswith("OBJ l 1 (line ")
    # everything else is the workpiece: the two boxes' 24 triangles, named by their objects
    assert {name: layer.faces for name, layer in program.workpiece.layers.items()} == {"BASE": 12, "WEB": 12}


def test_obj_units_option_scales_a_file_without_units(tmp_path):
    program = cad2robot.load(SAMPLES / "tjoint_labelled.obj", units="cm")
    assert program.units == "cm"
    assert mm(program.paths[0].segments[1].points_m[0]) == pytest.approx([200, 1050, 100])
    assert not any(w.code is WarningCode.UNITLESS for w in program.warnings)


def test_obj_errors_name_the_line(tmp_path):
    file = tmp_path / "bad.obj"
    file.write_text("o PLATE\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no WELD 0 150 21 10 0\nl 1 x\n")
    with pytest.raises(InputError) as caught:
        cad2robot.load(file)
    assert caught.value.line == 7 and "'l'" in str(caught.value)


PLY_HEADER = """ply
format ascii 1.0
comment cad2robot test: a plate with two labelled seams and one construction edge
comment label 1 WELD 0 150 21.3 10 0
comment label 2 WELD 1 0 0 100 0
element vertex 7
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
element edge 4
property int vertex1
property int vertex2
property uchar label
end_header
0 0 0
300 0 0
300 200 0
0 200 0
50 100 0
250 100 0
50 100 40
3 0 1 2
3 0 2 3
6 4 2
4 5 1
0 1 0
"""


def test_ply_edges_with_a_label_property_are_the_drawn_coordinates(tmp_path):
    file = tmp_path / "plate.ply"
    file.write_text(PLY_HEADER.replace("element edge 4", "element edge 3"))
    program = cad2robot.load(file)
    (path,) = program.paths
    approach, weld = path.segments
    assert approach.kind is SegmentKind.APPROACH and weld.kind is SegmentKind.WELD
    assert mm(approach.points_m) == pytest.approx(np.array([[50, 100, 40], [50, 100, 0]]))
    assert mm(weld.points_m) == pytest.approx(np.array([[50, 100, 0], [250, 100, 0]]))
    assert weld.source.entity == "PLY edge 1" and weld.label.current_a == 150.0
    # the edge with label 0 (no comment names it) is a workpiece line; the faces are the workpiece
    assert program.workpiece.layers["plate.ply"].entities == 1
    assert program.workpiece.faces_m.shape == (2, 3, 3)


def test_ply_file_comment_labels_every_edge(tmp_path):
    file = tmp_path / "one.ply"
    text = (PLY_HEADER.replace("comment label 1 WELD 0 150 21.3 10 0\ncomment label 2 WELD 1 0 0 100 0\n",
                               "comment label WELD 0 150 21.3 10 0\n")
            .replace("element edge 4\nproperty int vertex1\nproperty int vertex2\nproperty uchar label\n",
                     "element edge 1\nproperty int vertex1\nproperty int vertex2\n")
            .replace("6 4 2\n4 5 1\n0 1 0\n", "4 5\n"))
    file.write_text(text)
    (path,) = cad2robot.load(file).paths
    assert mm(path.segments[0].points_m) == pytest.approx(np.array([[50, 100, 0], [250, 100, 0]]))


def test_glb_lines_are_the_drawn_coordinates(tmp_path):
    scene = trimesh.Scene()
    scene.add_geometry(box_mesh((0, 0, 0), (0.3, 0.2, 0.01)), geom_name="PLATE")
    drawn = np.array([[0.05, 0.1, 0.01], [0.12, 0.1, 0.01], [0.25, 0.13, 0.01]])
    scene.add_geometry(trimesh.load_path(drawn), geom_name=LABEL)
    scene.export(tmp_path / "plate.glb")
    (path,) = cad2robot.load(tmp_path / "plate.glb").paths
    assert path.segments[0].points_m == pytest.approx(drawn)  # glTF is metres, like the IR


def test_a_mesh_without_seams_is_refused_without_detect_seams(tmp_path, capsys):
    assert main(["inspect", str(SAMPLES / "tjoint_plates.stl")]) == 2
    err = capsys.readouterr().err
    assert "the mesh has no seams" in err and "--detect-seams" in err and len(err.strip().splitlines()) == 1


def test_detect_seams_is_refused_for_a_dxf():
    with pytest.raises(InputError, match="--detect-seams applies to mesh files, not .dxf drawings"):
        cad2robot.load(SAMPLES / "book_linear_weld.dxf", detect_seams=True, label=LABEL)


# ---------------------------------------------------------------- detected seams


def detected(file, **options):
    return cad2robot.load(file, detect_seams=True, label=LABEL, **options)


def seam_lines(program) -> list[np.ndarray]:
    out = []
    for path in program.paths:
        (segment,) = path.segments
        out.append(mm(segment.points_m))
    return out


def matches(found: list[np.ndarray], expected: list[np.ndarray], tol: float) -> bool:
    """Each expected line is one found line (either direction), every point within tol mm."""
    if len(found) != len(expected):
        return False
    left = list(found)
    for line in expected:
        for k, other in enumerate(left):
            if other.shape == line.shape and (np.abs(other - line).max() <= tol or np.abs(other[::-1] - line).max() <= tol):
                del left[k]
                break
        else:
            return False
    return True


def test_the_tjoint_sample_seams_are_where_the_web_meets_the_base():
    program = detected(SAMPLES / "tjoint_plates.stl")
    assert matches(seam_lines(program), tjoint_lines(), 1e-9)
    for path in program.paths:
        source = path.segments[0].source
        assert source.layer == LABEL and len(source.parts) == 2 and source.parts[0] != source.parts[1]
        assert not path.has_approach and not path.has_escape  # generated, as for a drawn seam without them
    # the workpiece is the welded assembly, each face named by its part
    assert set(program.workpiece.face_layers) == set(program.paths[0].segments[0].source.parts)


@pytest.mark.parametrize("seed", range(12))
def test_tjoint_seams_in_any_rigid_placement(tmp_path, seed):
    rotation, offset = random_placement(seed)
    parts = [box_mesh(*samples.BASE, rotation, offset), box_mesh(*samples.WEB, rotation, offset)]
    file = tmp_path / "placed.stl"
    trimesh.util.concatenate(parts).export(file)
    expected = [line @ rotation.T + offset for line in tjoint_lines()]
    assert matches(seam_lines(detected(file)), expected, 0.1)


def work_angles(program, cell):
    """For every sample of every weld: the angle of the planned torch axis to each plate, measured in the
    plane across the seam (the work angle), from numpy on the plates' normals (+z base, +-y web)."""
    from compiler.path.pieces import build_path

    out = []
    for index, path in enumerate(program.paths):
        model = build_path(index, path, program, cell.settings, np.zeros(3))
        for piece in model.pieces:
            if not piece.arc_on:
                continue
            tangent = piece.tangent
            z = piece.R[:, :, 2]
            across = z - np.einsum("ij,ij->i", z, tangent)[:, None] * tangent
            across /= np.linalg.norm(across, axis=1)[:, None]
            side = np.sign(piece.p[0, 1] * 1000.0 - 100.0)  # +1: the web's +y face, -1: its -y face
            for normal in (np.array([0.0, 0.0, 1.0]), np.array([0.0, side, 0.0])):
                out.append(np.degrees(np.arcsin(np.clip(-(across @ normal), -1, 1))))
    return np.concatenate(out)


def test_detected_tjoint_torch_is_at_45_deg_to_each_plate():
    cell = cad2robot.load_cell("irb1400")
    angles = work_angles(detected(SAMPLES / "tjoint_plates.stl"), cell)
    assert angles.size > 100
    assert np.abs(angles - 45.0).max() <= 0.5


def test_the_tube_frame_sample_has_a_seam_along_each_side_of_each_tube_foot():
    """Round each tube's foot the seam turns 90 deg at the corners: split there (default corner_deg 45),
    each side stops corner_setback_mm (default 5) short of the corners: 4 x 4 seams of 40 - 2 x 5 mm."""
    program = detected(SAMPLES / "tube_frame.stl")
    expected = []
    for (x0, y0, z), (x1, y1, _) in samples.TUBES:
        expected += [np.array([[x0 + 5, y, z], [x1 - 5, y, z]]) for y in (y0, y1)]
        expected += [np.array([[x, y0 + 5, z], [x, y1 - 5, z]]) for x in (x0, x1)]
    found = seam_lines(program)
    assert len(found) == 16
    assert matches(found, expected, 1e-6)
    assert [round(p.segments[0].length_m * 1000.0, 6) for p in program.paths] == [30.0] * 16
    wider = cad2robot.load_cell("irb1400", seams={"corner_setback_mm": 10.0})
    assert {round(p.segments[0].length_m * 1000.0, 6) for p in detected(SAMPLES / "tube_frame.stl", cell=wider).paths} == {20.0}
    # a corner turning less than corner_deg stays in one seam: each foot is one closed seam of 160 mm
    whole = cad2robot.load_cell("irb1400", seams={"corner_deg": 120.0})
    loops = detected(SAMPLES / "tube_frame.stl", cell=whole).paths
    assert len(loops) == 4 and all(len(p.segments) == 1 for p in loops)
    assert [round(p.segments[0].length_m * 1000.0, 6) for p in loops] == [160.0] * 4
    assert all(np.allclose(p.segments[0].points_m[0], p.segments[0].points_m[-1]) for p in loops)


def test_seam_limits_drop_short_and_out_of_range_seams():
    from importers.seams import SeamSettings

    cell = cad2robot.load_cell("irb1400", seams={"min_length_mm": 100.0})
    with pytest.raises(InputError, match="found no seam"):
        cad2robot.load(SAMPLES / "tube_frame.stl", detect_seams=True, label=LABEL, cell=cell)
    assert SeamSettings().min_angle_rad == pytest.approx(math.radians(30))
    cell = cad2robot.load_cell("irb1400", seams={"min_angle_deg": 95.0})
    with pytest.raises(InputError, match="found no seam"):
        cad2robot.load(SAMPLES / "tjoint_plates.stl", detect_seams=True, label=LABEL, cell=cell)


def write_obj(file, named_meshes) -> None:
    """An OBJ file of (name, vertices, faces) objects, each its own `o` block."""
    lines, count = [], 0
    for name, vertices, faces in named_meshes:
        lines.append(f"o {name}")
        lines += [f"v {x} {y} {z}" for x, y, z in vertices]
        lines += [f"f {a + 1 + count} {b + 1 + count} {c + 1 + count}" for a, b, c in faces]
        count += len(vertices)
    file.write_text("\n".join(lines) + "\n")


def edge_uses(faces) -> np.ndarray:
    """How many faces use each undirected edge: the oracle's count, plain numpy."""
    faces = np.asarray(faces)
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, uses = np.unique(edges, axis=0, return_counts=True)
    return uses


def refusal(file, capsys) -> str:
    """The one line `inspect --detect-seams` prints for `file`, after checking it exits 2 without a traceback."""
    capsys.readouterr()
    assert main(["inspect", str(file), "--detect-seams", "--label", LABEL]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    return err


def test_an_open_part_is_refused_naming_it(tmp_path, capsys):
    base = box_mesh(*samples.BASE)
    web = box_mesh(*samples.WEB)
    open_faces = web.faces[2:]  # its bottom (the first two triangles) is missing
    expected_open = int(np.count_nonzero(edge_uses(open_faces) == 1))
    assert expected_open == 4  # the rim of the missing square; its diagonal went with both halves
    file = tmp_path / "open.obj"
    write_obj(file, [("BASE", base.vertices, base.faces), ("WEB", web.vertices, open_faces)])
    with pytest.raises(InputError) as caught:
        detected(file)
    message = str(caught.value)
    assert "part 'WEB' is not a closed solid" in message
    assert f"{expected_open} open edge(s)" in message
    assert "close the mesh" in message and "--workpiece" in message
    assert "part 'WEB'" in refusal(file, capsys)


def test_a_part_with_a_fin_on_an_edge_is_refused_as_non_manifold(tmp_path, capsys):
    base = box_mesh(*samples.BASE)
    web = box_mesh(*samples.WEB)
    # one more triangle on an edge of the web's top: that edge now bounds three faces
    a, b = web.faces[-1][:2]
    tip = web.vertices[a] + np.array([0.0, 0.0, 50.0])
    vertices = np.vstack([web.vertices, tip])
    faces = np.vstack([web.faces, [[a, b, len(web.vertices)]]])
    uses = edge_uses(faces)
    file = tmp_path / "fin.obj"
    write_obj(file, [("BASE", base.vertices, base.faces), ("WEB", vertices, faces)])
    message = refusal(file, capsys)
    assert "part 'WEB' is not a closed solid" in message
    assert f"{int(np.count_nonzero(uses > 2))} non-manifold edge(s)" in message
    assert f"{int(np.count_nonzero(uses == 1))} open edge(s)" in message  # the fin's two free sides


def test_a_part_with_one_face_turned_over_is_refused(tmp_path, capsys):
    base = box_mesh(*samples.BASE)
    web = box_mesh(*samples.WEB)
    faces = np.array(web.faces)
    faces[5] = faces[5][::-1]
    assert (edge_uses(faces) == 2).all()  # still closed: only its turn is wrong
    file = tmp_path / "turned.obj"
    write_obj(file, [("BASE", base.vertices, base.faces), ("WEB", web.vertices, faces)])
    message = refusal(file, capsys)
    # the three edges of the turned triangle each join two faces that run them the same way
    assert "part 'WEB' is not a closed solid (3 edge(s) between faces turned opposite ways)" in message


def test_a_closed_part_with_a_degenerate_face_still_gives_its_seams(tmp_path):
    base = box_mesh(*samples.BASE)
    web = box_mesh(*samples.WEB)
    faces = np.vstack([web.faces, [[0, 0, 1]]])  # no area, no edge: manifold3d drops it too
    file = tmp_path / "degenerate.obj"
    write_obj(file, [("BASE", base.vertices, base.faces), ("WEB", web.vertices, faces)])
    assert matches(seam_lines(detected(file)), tjoint_lines(), 1e-9)


def test_detect_seams_needs_a_weld_label():
    with pytest.raises(InputError, match="needs the WELD label"):
        cad2robot.load(SAMPLES / "tjoint_plates.stl", detect_seams=True)
    from importers.seams import SeamSettings

    with pytest.raises(InputError, match="out of range"):
        cad2robot.load(SAMPLES / "tjoint_plates.stl", seams=SeamSettings(LABEL, min_angle_rad=2.0, max_angle_rad=1.0))
    with pytest.raises(InputError, match="arc-off"):
        cad2robot.load(SAMPLES / "tjoint_plates.stl", detect_seams=True, label="WELD 1 0 0 100 0")
    cell = cad2robot.load_cell("irb1400", seams={"default_label": "WELD 0 200 24 9.5 8 0"})
    program = cad2robot.load(SAMPLES / "tjoint_plates.stl", detect_seams=True, cell=cell)
    assert {p.segments[0].label.text for p in program.paths} == {"WELD 0 200 24 9.5 8 0"}


def test_inspect_json_lists_detected_seams_like_drawn_ones(capsys):
    import json

    assert main(["inspect", str(SAMPLES / "tjoint_plates.stl"), "--detect-seams", "--label", LABEL, "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    segments = [path["segments"][0] for path in document["paths"]]
    found = [np.array(s["points_mm"]) for s in segments]
    assert matches(found, tjoint_lines(), 1e-6)
    for s in segments:
        assert s["layer"] == LABEL and s["kind"] == "weld" and s["label"]["speed_mm_s"] == 8.0
        assert len(s["source"]["parts"]) == 2 and s["source"]["entity"].startswith("seam ")


@pytest.mark.parametrize("sample", ["tjoint_plates.stl", "tube_frame.stl"])
def test_check_and_compile_plan_the_detected_seams_on_irb1400(sample, tmp_path, capsys):
    args = [str(SAMPLES / sample), "--detect-seams", "--label", LABEL, "--robot", "irb1400"]
    assert main(["check", *args]) == 0
    assert main(["compile", *args, "-o", str(tmp_path)]) == 0
    (program,) = [p for p in tmp_path.iterdir() if p.name != "ARCSTOP.sys"]  # the cell's arc-stop module beside it
    seams = len(detected(SAMPLES / sample).paths)
    assert seams == {"tjoint_plates.stl": 2, "tube_frame.stl": 16}[sample]
    # the default cell lights the arc with its I/O routine: once per seam, with the label's values
    assert program.read_text(encoding="latin-1").count("    weld_on 180, 22.5, 0;") == seams


def test_the_mesh_samples_regenerate_byte_identically(tmp_path):
    import subprocess

    subprocess.run([sys.executable, str(SAMPLES / "make_mesh_samples.py"), str(tmp_path)], check=True, capture_output=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(samples.SAMPLES)
    for name in samples.SAMPLES:
        assert (tmp_path / name).read_bytes() == (SAMPLES / name).read_bytes(), name


def test_the_cell_refuses_bad_seam_settings():
    from compiler.errors import CellError

    with pytest.raises(CellError, match="seams.min_angle_deg"):
        cad2robot.load_cell("irb1400", seams={"min_angle_deg": 120.0, "max_angle_deg": 100.0})
    with pytest.raises(CellError, match="seams.default_label"):
        cad2robot.load_cell("irb1400", seams={"default_label": "WELD 0 150 21"})
    with pytest.raises(CellError, match="unknown key"):
        cad2robot.load_cell("irb1400", seams={"min_angle": 20.0})


def test_label_without_detect_seams_is_refused(capsys):
    assert main(["inspect", str(SAMPLES / "tjoint_labelled.obj"), "--label", LABEL]) == 2
    assert "--detect-seams is not given" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["inspect", "check", "compile", "preview"])
def test_every_command_that_reads_a_drawing_takes_the_mesh_options(command):
    from cad2robot.cli import build_parser
    from cad2robot.options import reader_options

    parser, _ = build_parser()
    args = parser.parse_args([command, "x.stl", "--detect-seams", "--label", LABEL, "--units", "inch"]
                             + ([] if command == "inspect" else ["--robot", "irb1400"]))
    options = reader_options(args)
    assert (options.seams.label, options.units) == (LABEL, "inch")


def test_preview_page_of_detected_seams(tmp_path):
    page = tmp_path / "tjoint.html"
    assert main(["preview", str(SAMPLES / "tjoint_plates.stl"), "--detect-seams", "--label", LABEL,
                 "--robot", "irb1400", "--html", str(page)]) == 0
    # the legend counts the two detected 300 mm fillets (the web's length, by hand)
    assert "2 seams, 600.0 mm in all" in page.read_text(encoding="utf-8")


def test_a_seam_is_split_where_it_passes_from_one_part_to_the_next(tmp_path):
    """Two webs end to end on one base: the fillet line y = 95 runs past both, but a seam joins two
    parts, so it is two seams of 150 mm each, named by their parts; the webs' butt is flush (no seam)."""
    (x0, y0, z0), (x1, y1, z1) = samples.WEB
    lines = []
    count = 0
    for name, (lo, hi) in (("BASE", samples.BASE), ("WEB A", ((x0, y0, z0), (150.0, y1, z1))),
                           ("WEB B", ((150.0, y0, z0), (x1, y1, z1)))):
        corners, triangles = samples.box(lo, hi)
        lines.append(f"o {name}")
        lines += [f"v {x} {y} {z}" for x, y, z in corners]
        lines += [f"f {a + 1 + count} {b + 1 + count} {c + 1 + count}" for a, b, c in triangles]
        count += len(corners)
    file = tmp_path / "two_webs.obj"
    file.write_text("\n".join(lines) + "\n")
    program = detected(file)
    expected = [np.array([[xa, y, z0], [xb, y, z0]]) for y in (y0, y1) for xa, xb in ((x0, 150.0), (150.0, x1))]
    segments = [s for p in program.paths for s in p.segments]
    assert matches([mm(s.points_m) for s in segments], expected, 1e-6)
    # the two seams of a side meet end to end, so they chain into one path, as drawn lines would
    assert [len(p.segments) for p in program.paths] == [2, 2]
    parts = sorted(s.source.parts for s in segments)
    assert parts == [("BASE", "WEB A"), ("BASE", "WEB A"), ("BASE", "WEB B"), ("BASE", "WEB B")]


def test_binary_ply_edges_with_a_label_property(tmp_path):
    import struct

    header = ("ply\nformat binary_little_endian 1.0\ncomment label 1 WELD 0 150 21.3 10 0\n"
              "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\n"
              "element edge 2\nproperty int vertex1\nproperty int vertex2\nproperty uchar label\nend_header\n")
    body = b"".join(struct.pack("<3f", *v) for v in [(0, 0, 0), (300, 0, 0), (0, 200, 0), (50, 100, 0), (250, 100, 0)])
    body += struct.pack("<B3i", 3, 0, 1, 2) + struct.pack("<2iB", 3, 4, 1) + struct.pack("<2iB", 0, 2, 0)
    file = tmp_path / "plate.ply"
    file.write_bytes(header.encode("ascii") + body)
    program = cad2robot.load(file)
    (path,) = program.paths
    assert mm(path.segments[0].points_m) == pytest.approx(np.array([[50, 100, 0], [250, 100, 0]]))
    assert program.workpiece.layers["plate.ply"].entities == 1 and program.workpiece.faces_m.shape == (1, 3, 3)
