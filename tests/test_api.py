"""The public face: `import cad2robot` and its five functions work as the README shows them.

The README's Python example is run as written; each function is checked against the stage it wraps.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import cad2robot
import post_fixtures as fx
from support import REPO

README = REPO / "README.md"


def readme_example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text.split("## Python API", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs_as_written(tmp_path):
    # run it from a copy of the samples so `out/` lands in the test's folder, not the checkout
    (tmp_path / "samples").symlink_to(REPO / "samples")
    proc = subprocess.run([sys.executable, "-c", readme_example()], cwd=tmp_path, capture_output=True, text=True,
                          timeout=300, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert proc.returncode == 0, proc.stderr
    cycle, files = proc.stdout.splitlines()[0].split(" ", 1)
    prg = fx.file_name("rapid-s4c", "book_linear_weld")  # 8 characters on the S4C+ (8.3): book_j5s.prg
    assert prg == "book_j5s.prg"
    assert float(cycle) > 0 and files == str(sorted([prg, "ARCSTOP.sys"]))
    assert proc.stdout.splitlines()[1] == str([f"out/{prg}", "out/ARCSTOP.sys"])
    assert (tmp_path / "out" / prg).read_bytes().startswith(b"%%%")


def test_compile_writes_what_emit_gives_and_the_cli_writes(tmp_path):
    sample = REPO / "samples" / "book_linear_weld.dxf"
    planned = cad2robot.plan(cad2robot.load(sample), cad2robot.load_cell("irb1400"))
    files = cad2robot.emit(planned)
    result = cad2robot.compile(sample, robot="irb1400", out_dir=tmp_path / "api")
    assert [p.name for p in result.written] == list(files)
    prg = fx.file_name("rapid-s4c", "book_linear_weld")
    assert result.written[0].read_bytes() == files[prg]
    from cad2robot.cli import main

    assert main(["compile", str(sample), "--robot", "irb1400", "-o", str(tmp_path / "cli")]) == 0
    assert (tmp_path / "cli" / prg).read_bytes() == files[prg]


def test_emit_defaults_to_the_robot_language_and_names_other_targets():
    sample = REPO / "samples" / "book_linear_weld.dxf"
    planned = cad2robot.plan(cad2robot.load(sample), cad2robot.load_cell("hp6"))
    assert list(cad2robot.emit(planned)) == [fx.file_name("inform", "book_linear_weld")]
    from compiler.errors import CellError

    with pytest.raises(CellError, match="--force-target"):
        cad2robot.emit(planned, "rapid")
    assert list(cad2robot.emit(planned, "rapid", force_target=True)) == ["book_linear_weld.mod", "ARCSTOP.sys"]


def test_load_cell_overrides_by_section_in_file_units():
    cell = cad2robot.load_cell("irb1400", torch={"turn_deg": 90, "approach_mm": 30}, thresholds={"wrist_deg": 12})
    assert cell.robot.name == "irb1400"
    assert cell.settings.turn_rad == pytest.approx(0.5 * 3.141592653589793)
    assert cell.settings.approach_m == pytest.approx(0.030)
    assert cell.settings.threshold("wrist") == pytest.approx(12 * 3.141592653589793 / 180)
    from compiler.errors import CellError

    with pytest.raises(CellError, match="torch.turn_degs"):
        cad2robot.load_cell("irb1400", torch={"turn_degs": 90})
    with pytest.raises(CellError, match="unknown robot 'kr6'"):
        cad2robot.load_cell("kr6")


def test_a_failed_plan_raises_with_every_failure_and_a_report():
    from compiler.errors import PlanningError

    program = cad2robot.load(REPO / "samples" / "book_linear_weld.dxf")
    cell = cad2robot.load_cell("irb1400", wobj={"origin_mm": [2500.0, 0.0, 0.0]})
    with pytest.raises(PlanningError) as info:
        cad2robot.plan(program, cell)
    error = info.value
    assert error.failures and all(f.check for f in error.failures)
    assert error.report.to_dict()["failures"] == [f.to_dict() for f in error.failures]
    assert isinstance(error, cad2robot.Cad2RobotError) and "\n" not in str(error)


def test_the_command_is_the_packages_cli():
    import tomllib

    data = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert data["project"]["scripts"]["cad2robot"] == "cad2robot.cli:main"
    assert set(cad2robot.__all__) >= {"load", "load_cell", "plan", "emit", "compile"}


def test_the_shared_core_loads_without_the_stages_above_it():
    code = ("import sys, cad2robot.core.units, cad2robot.core.errors, cad2robot.core.curves, cad2robot.core.files; "
            "print(sorted(m for m in ('compiler', 'importers', 'postprocessors', 'cad2robot.api') if m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"
