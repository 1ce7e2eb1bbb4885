"""docs/architecture.md's promise: a new check is one file in compiler/constraints/ plus its cell key.

A copy of the project gets exactly the documented example files (a cable-twist check, and a clearance of
a new body kind, the wire-feed connector) and a hand-made torch-tilt check, and nothing else; each then
loads its cell key, fails a plan with its place and value (through the API and through `check`), and
adds its report column. The values are compared with the test's own geometry: the tilt of the torch axis
and the connector's distance to the plate and the table, from the failure's joints (plain numpy).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from support import REPO, SAMPLES

DOC = REPO / "docs" / "architecture.md"

# the hand-made check: the torch axis within torch_tilt_deg of pointing straight down (work-object -z)
TORCH_TILT = '''"""Torch tilt: the torch axis stays within torch_tilt_deg of straight down (the work object's -z)."""

from __future__ import annotations

import numpy as np

from cad2robot.core.units import DEG
from compiler.constraints import PATH, Constraint, Sense
from compiler.cell.settings import Field, Threshold


class TorchTilt(Constraint):
    name = "torch_tilt"
    order = 66
    stage = PATH
    what = "torch tilt from vertical"
    hint = "change the work or travel angle, or tilt the work object"
    unit = "deg"
    sense = Sense.MAX
    per_si = 1.0 / DEG
    setting = Threshold("torch_tilt_deg", Field("number", 0.0, 180.0), 180.0, DEG)
    report_key = "max_torch_tilt_deg"
    table = ("tilt deg", ".0f", 1.0)

    def applies_to(self, ctx) -> bool:
        return ctx.poses is not None

    def values(self, ctx) -> np.ndarray:
        down = np.clip(-ctx.poses[:, 2, 2], -1.0, 1.0)
        return np.where(ctx.reachable, np.degrees(np.arccos(down)), 0.0)


CONSTRAINT = TorchTilt()
'''

SCRIPT = r"""
import json, cad2robot
from compiler.constraints import CONSTRAINTS
from compiler.errors import CellError, PlanningError
out = {"names": [c.name for c in CONSTRAINTS]}
program = cad2robot.load("samples/book_linear_weld.dxf")
planned = cad2robot.plan(program, cad2robot.load_cell("irb1400"))
out["rows"] = [s.to_dict() for s in planned.report.segments]
def failures(**keys):
    try:
        cad2robot.plan(program, cad2robot.load_cell("irb1400", **keys))
    except PlanningError as error:
        return [dict(f.to_dict(), q=list(f.q) if f.q is not None else None) for f in error.failures]
out["twist"] = failures(thresholds={"cable_twist_deg": 0})
out["tilt"] = failures(thresholds={"torch_tilt_deg": 1})
out["connector"] = failures(collision={"connector_clearance_mm": 400})
out["refused"] = []
for keys in ({"thresholds": {"cable_twist_deg": 800}}, {"collision": {"connector_clearance_mm": -1}}):
    try:
        cad2robot.load_cell("irb1400", **keys)
    except CellError as error:
        out["refused"].append(str(error))
print(json.dumps(out))
"""


def _examples(text: str) -> dict[str, str]:
    """{file: code} of every worked example of the docs' constraint table."""
    out = {}
    for part in text.split("### Worked example")[1:]:
        file = re.search(r"`(compiler/constraints/\w+\.py)`", part).group(1)
        out[file] = re.search(r"```python\n(.*?)```", part, re.S).group(1)
    return out


@pytest.fixture(scope="module")
def copy(tmp_path_factory):
    """A copy of the project with the documented examples and the torch-tilt check added."""
    root = tmp_path_factory.mktemp("project")
    examples = _examples(DOC.read_text(encoding="utf-8"))
    assert set(examples) == {"compiler/constraints/cable_twist.py", "compiler/constraints/connector_clearance.py"}
    for package in ("cad2robot", "compiler", "importers", "postprocessors", "samples"):
        shutil.copytree(REPO / package, root / package, ignore=shutil.ignore_patterns("__pycache__"))
    for file, code in {**examples, "compiler/constraints/torch_tilt.py": TORCH_TILT}.items():
        assert not (root / file).exists()
        (root / file).write_text(code, encoding="utf-8")
    return root


def _run(copy, *args, check=True):
    proc = subprocess.run([sys.executable, *args], cwd=copy, capture_output=True, text=True, timeout=600,
                          env={**os.environ, "PYTHONPATH": str(copy)})
    if check:
        assert proc.returncode == 0, proc.stderr
    return proc


@pytest.fixture(scope="module")
def planned(copy):
    return json.loads(_run(copy, "-c", SCRIPT).stdout.splitlines()[-1])


def test_each_new_file_is_in_the_table_in_its_order(planned):
    names = planned["names"]
    assert names.index("cable_twist") == names.index("joint_speed") + 1  # order 65: after joint_speed (60)
    assert names.index("torch_tilt") == names.index("cable_twist") + 1  # 66
    assert names.index("connector_clearance") == names.index("link_clearance") + 1  # 92: after the arm's (91)


def test_the_documented_constraint_is_one_file(planned):
    assert all(isinstance(s["max_cable_twist_deg"], float) and 0 <= s["max_cable_twist_deg"] <= 400
               for s in planned["rows"])
    twist = [f for f in planned["twist"] if f["check"] == "cable_twist"]
    assert twist and twist[0]["layer"] is not None and twist[0]["threshold"] == 0.0
    assert "axis 6 twist is" in twist[0]["message"] and "above the allowed 0 deg" in twist[0]["message"]
    assert any("thresholds.cable_twist_deg" in text and "800" in text for text in planned["refused"])


def _tcp_poses(q_rows):
    import cad2robot

    cell = cad2robot.load_cell("irb1400")
    return np.array([np.linalg.inv(cell.wobj) @ cell.robot.fk(np.asarray(q)) @ cell.tool.tcp for q in q_rows])


def test_a_hand_made_check_of_the_torch_poses_is_one_file(planned):
    tilt = [f for f in planned["tilt"] if f["check"] == "torch_tilt"]
    assert tilt and all(f["layer"] is not None and f["threshold"] == 1.0 for f in tilt)
    assert all("torch tilt from vertical is" in f["message"] and "above the allowed 1 deg" in f["message"]
               for f in tilt)
    # the value is the torch axis' angle from straight down at the failure's joints
    poses = _tcp_poses([f["q"] for f in tilt])
    oracle = np.degrees(np.arccos(-poses[:, 2, 2]))
    np.testing.assert_allclose([f["value"] for f in tilt], oracle, atol=1e-6)
    # and every segment's row has its largest tilt, at least the tilt where a failure was said
    rows = {(s["path"], s["segment"]): s["max_torch_tilt_deg"] for s in planned["rows"]}
    assert all(0.0 <= v <= 180.0 for v in rows.values())
    for f, value in zip(tilt, oracle):
        assert rows[(f["path"], f["segment"])] >= value - 1e-3


def _point_to_triangles(p, tri) -> float:
    """Least distance from point p (3,) to triangles (T, 3, 3): the plane where the foot is inside, else the edges."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1)[:, None]
    height = np.einsum("ij,ij->i", p - a, n)
    foot = p - height[:, None] * n
    inside = np.ones(len(tri), dtype=bool)
    for u, v in ((a, b), (b, c), (c, a)):
        inside &= np.einsum("ij,ij->i", np.cross(v - u, foot - u), n) >= 0.0
    best = np.where(inside, np.abs(height), np.inf)
    for u, v in ((a, b), (b, c), (c, a)):
        t = np.clip(np.einsum("ij,ij->i", p - u, v - u) / np.einsum("ij,ij->i", v - u, v - u), 0.0, 1.0)
        best = np.minimum(best, np.linalg.norm(p - (u + t[:, None] * (v - u)), axis=1))
    return float(best.min())


def _point_to_box(p, pose, size) -> float:
    local = np.linalg.inv(pose) @ np.append(p, 1.0)
    return float(np.linalg.norm(np.maximum(np.abs(local[:3]) - np.asarray(size) / 2.0, 0.0)))


def test_a_clearance_of_a_new_body_kind_is_one_file(planned):
    import cad2robot

    found = [f for f in planned["connector"] if f["check"] == "connector_clearance"]
    assert found and all(f["threshold"] == 400.0 and f["unit"] == "mm" for f in found)
    assert all("feed connector clearance is" in f["message"] and "below the threshold 400 mm" in f["message"]
               and "feed connector / " in f["message"] for f in found)
    # the value: the connector sphere's distance to the drawn plate and the table, less its radius
    cell = cad2robot.load_cell("irb1400")
    program = cad2robot.load(SAMPLES / "book_linear_weld.dxf")
    faces = np.asarray(program.workpiece.faces_m).reshape(-1, 3, 3) @ cell.wobj[:3, :3].T + cell.wobj[:3, 3]
    (table,) = [x for x in cell.fixtures if x.kind == "box"]
    at = np.array([0.04, 0.0, 0.09, 1.0])
    for f in found:
        centre = (cell.robot.link_frames(np.asarray(f["q"])[None])[0, 6] @ at)[:3]
        oracle = min(_point_to_triangles(centre, faces), _point_to_box(centre, table.pose, table.size_m)) - 0.020
        assert f["value"] == pytest.approx(oracle * 1e3, abs=1e-3)
    rows = planned["rows"]
    assert all(isinstance(s["min_connector_clearance_mm"], float) and s["connector_closest"] is not None
               for s in rows)
    assert any("connector_clearance_mm" in text for text in planned["refused"])


def test_the_new_checks_take_effect_in_check_and_its_report(copy, tmp_path):
    shipped = (copy / "compiler" / "data" / "cells" / "irb1400.toml").read_text(encoding="utf-8")
    assert shipped.count("[thresholds]\n") == 1 and shipped.count("[collision]\n") == 1
    cell = tmp_path / "strict.toml"
    cell.write_text(shipped.replace("[thresholds]\n", "[thresholds]\ntorch_tilt_deg = 1.0\n")
                    .replace("[collision]\n", "[collision]\nconnector_clearance_mm = 400.0\n"), encoding="utf-8")
    report = tmp_path / "report.json"
    proc = _run(copy, "-m", "cad2robot", "check", "samples/book_linear_weld.dxf", "--cell", str(cell),
                "--report", str(report), check=False)
    assert proc.returncode == 3, proc.stderr
    assert "FAIL torch_tilt: " in proc.stdout and "FAIL connector_clearance: " in proc.stdout
    document = json.loads(report.read_text(encoding="utf-8"))
    assert {"torch_tilt", "connector_clearance"} <= {f["check"] for f in document["failures"]}
    assert all("max_torch_tilt_deg" in s and "min_connector_clearance_mm" in s for s in document["segments"])
    # with the shipped thresholds both hold, and `check`'s table shows their columns
    proc = _run(copy, "-m", "cad2robot", "check", "samples/book_linear_weld.dxf", "--robot", "irb1400")
    header = proc.stdout.splitlines()[0]
    assert "tilt deg" in header and "connector mm" in header


def test_the_project_itself_has_no_such_check():
    from compiler.constraints import CONSTRAINTS

    names = [c.name for c in CONSTRAINTS]
    assert not {"cable_twist", "torch_tilt", "connector_clearance"} & set(names)
