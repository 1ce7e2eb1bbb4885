"""Mesh scenes: glTF/GLB lines named with WELD labels become paths; faces are workpiece."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from importers import load
from importers.errors import InputError
from importers.ir import SegmentKind

APPROACH = "WELD 1 0 0 0 100 0"
WELD = "WELD 0 150.0 21.3 10 0"
ESCAPE = "WELD 1 0 0 0 100 50"


def book_scene() -> trimesh.Scene:
    """The book's linear weld in metres (glTF's unit), the weld drawn as a 3-point line."""
    scene = trimesh.Scene()
    plate = trimesh.creation.box(extents=(0.3, 0.2, 0.01))
    scene.add_geometry(plate, geom_name="PLATE", node_name="plate",
                       transform=trimesh.transformations.translation_matrix([0.15, 0.1, 0.005]))
    scene.add_geometry(trimesh.load_path(np.array([[0.05, 0.1, 0.06], [0.05, 0.1, 0.01]])),
                       geom_name=APPROACH, node_name="approach")
    # the weld in local coordinates, placed by its node 0.1 m along x
    scene.add_geometry(trimesh.load_path(np.array([[-0.05, 0.1, 0.01], [0.05, 0.1, 0.01], [0.15, 0.1, 0.01]])),
                       geom_name=WELD, node_name="seam",
                       transform=trimesh.transformations.translation_matrix([0.1, 0.0, 0.0]))
    scene.add_geometry(trimesh.load_path(np.array([[0.25, 0.1, 0.01], [0.25, 0.1, 0.06]])),
                       geom_name=ESCAPE, node_name="escape")
    return scene


def test_glb_scene_round_trip(tmp_path):
    file = tmp_path / "book.glb"
    book_scene().export(file)
    program = load(file)
    assert program.units == "m"
    (path,) = program.paths
    assert [s.kind for s in path.segments] == [SegmentKind.APPROACH, SegmentKind.WELD, SegmentKind.ESCAPE]
    weld = path.segments[1]
    assert weld.label.current_a == 150.0 and weld.label.speed_m_s == pytest.approx(0.01)
    assert weld.points_m == pytest.approx(np.array([[0.05, 0.1, 0.01], [0.15, 0.1, 0.01], [0.25, 0.1, 0.01]]))
    assert path.segments[0].start == pytest.approx([0.05, 0.1, 0.06])
    assert path.segments[2].end == pytest.approx([0.25, 0.1, 0.06])
    plate = program.workpiece.layers["PLATE"]
    assert plate.faces == 12 and plate.entities == 0
    # the box top lies at z = 10 mm after its node transform
    assert program.workpiece.faces_m[:, :, 2].max() == pytest.approx(0.01)
    assert program.workpiece.faces_m[:, :, 0].max() == pytest.approx(0.3)


def test_gl_lines_pairs_that_do_not_touch_stay_apart(tmp_path):
    scene = trimesh.Scene()
    lines = trimesh.path.Path3D(
        entities=[trimesh.path.entities.Line([0, 1]), trimesh.path.entities.Line([2, 3])],
        vertices=np.array([[0, 0, 0], [0.1, 0, 0], [0, 0.2, 0], [0.1, 0.2, 0]], dtype=float),
    )
    scene.add_geometry(lines, geom_name=WELD, node_name="two seams")
    scene.export(tmp_path / "two.glb")
    program = load(tmp_path / "two.glb")
    assert len(program.paths) == 2
    assert [p.segments[0].length_m for p in program.paths] == [pytest.approx(0.1), pytest.approx(0.1)]


def test_repeated_label_names_made_unique_by_trimesh_still_read(tmp_path):
    scene = trimesh.Scene()
    for k, y in enumerate((0.0, 0.1)):
        scene.add_geometry(trimesh.load_path(np.array([[0, y, 0], [0.1, y, 0]], dtype=float)),
                           geom_name=WELD, node_name=f"seam {k}")
    scene.export(tmp_path / "twice.gltf")
    program = load(tmp_path / "twice.gltf")
    assert [p.segments[0].label.text for p in program.paths] == [WELD, WELD]


def test_stl_is_workpiece_only_and_unitless(tmp_path):
    from cad2robot.core.errors import WarningCode
    from importers.mesh import read_workpiece

    trimesh.creation.box(extents=(300, 200, 10)).export(tmp_path / "plate.stl")
    drawing = read_workpiece(str(tmp_path / "plate.stl"))
    assert drawing.curves == () and drawing.units == "unitless"
    assert drawing.faces.shape == (12, 3, 3)
    assert np.abs(drawing.faces[:, :, 0]).max() == pytest.approx(150)  # read as mm
    assert [w.code for w in drawing.warnings] == [WarningCode.UNITLESS]
    assert "STL files carry no units" in drawing.warnings[0].text
    # as the drawing to weld, a mesh without seams is refused (tests/test_mesh_seams.py)
    with pytest.raises(InputError, match="the mesh has no seams"):
        load(tmp_path / "plate.stl")


def test_obj_lines_are_read_with_their_object_name(tmp_path):
    file = tmp_path / "seam.obj"
    file.write_text("o PLATE\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no WELD 0 150 21 10 0\nl 1 2\n")
    program = load(file)
    (path,) = program.paths
    assert path.segments[0].source.layer == "WELD 0 150 21 10 0"
    assert path.segments[0].source.entity == "OBJ l 1 (line 7)"
    assert program.workpiece.layers["PLATE"].faces == 1


def test_weld_named_surface_is_refused(tmp_path):
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.creation.box(extents=(1, 1, 1)), geom_name=WELD, node_name="oops")
    scene.export(tmp_path / "bad.glb")
    with pytest.raises(InputError, match="has faces"):
        load(tmp_path / "bad.glb")


def test_broken_file_is_an_input_error(tmp_path):
    file = tmp_path / "broken.glb"
    file.write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(InputError, match="cannot read the GLB file"):
        load(file)


def test_label_on_the_node_when_the_geometry_name_is_generic(tmp_path):
    scene = trimesh.Scene()
    scene.add_geometry(trimesh.load_path(np.array([[0, 0, 0], [0.1, 0, 0]], dtype=float)),
                       geom_name="Line001", node_name=WELD)
    scene.add_geometry(trimesh.load_path(np.array([[0, 0.1, 0], [0.1, 0.1, 0]], dtype=float)),
                       geom_name="Line002", node_name="construction line")
    scene.export(tmp_path / "nodes.glb")
    program = load(tmp_path / "nodes.glb")
    (path,) = program.paths
    assert path.segments[0].source.layer == WELD and path.segments[0].kind is SegmentKind.WELD
    assert program.workpiece.layers["Line002"].entities == 1
    assert program.workpiece.layers["Line002"].length_m == pytest.approx(0.1)
