"""INFORM jobs as a controller reads them: the V= unit, position levels of continuous welds, one
position variable per step, standard (pulse) jobs.

Every value is checked against hand-computed numbers or an independent re-reading (tests/checkers).
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest

import cad2robot
import post_fixtures as fx
from checkers import jbi_check, readback
from compiler.errors import CellError
from cad2robot.core.units import m_to_mm
from postprocessors import registry
from postprocessors.errors import EmitError


@pytest.fixture(autouse=True)
def fixed_date(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")


def job(planned, **settings) -> bytes:
    if settings:
        cell = dataclasses.replace(planned.cell, targets={"inform": settings})
        planned = dataclasses.replace(planned, cell=cell)
    (data,) = registry.get_target("inform").emit(planned).values()
    assert jbi_check.check(data) == []
    return data


def speeds(data: bytes) -> list[float]:
    return [float(m.group(1)) for m in re.finditer(rb"^MOV[LC] C\d{5} V=([\d.]+)", data, re.M)]


# ------------------------------------------------------------------ 1. the V= unit


# hand-computed: 1 mm/s = 6 cm/min = 60 mm/min = 60 / 25.4 in/min
@pytest.mark.parametrize("unit,per_mm_s", [("mm/s", 1.0), ("cm/min", 6.0), ("mm/min", 60.0),
                                           ("in/min", 2.3622047244)])
def test_every_v_is_written_in_the_cells_unit_and_the_job_says_which(unit, per_mm_s):
    planned = fx.make_program("hp6")
    data = job(planned, speed_unit=unit)
    parsed, _ = jbi_check.parse(data)
    assert parsed.speed_unit == unit
    lines = data.decode("ascii").split("\r\n")
    assert lines[lines.index("NOP") + 1] == f"'V= unit: {unit} (check pendant)"
    # the planned TCP speed of every linear and circular step (MOVC three times, the junction-free book)
    planned_mm_s = []
    for motion in planned.motions:
        if motion.kind.value == "linear":
            planned_mm_s.append(m_to_mm(motion.speed_m_s))
        elif motion.kind.value == "circular":
            planned_mm_s += [m_to_mm(motion.speed_m_s)] * 3
    written = speeds(data)
    assert len(written) == len(planned_mm_s)
    for v, mm_s in zip(written, planned_mm_s):
        assert v == pytest.approx(mm_s * per_mm_s, abs=0.05 + 1e-9)  # one decimal
    if unit == "cm/min":
        assert "MOVL C00003 V=60.0 PL=0" in lines  # the book's 10 mm/s weld: 60 cm/min, as RoboDK writes it


def test_the_default_unit_is_mm_s_and_said_in_the_first_comment():
    data = job(fx.make_program("hp6"))
    assert jbi_check.parse(data)[0].speed_unit == "mm/s"
    assert b"MOVL C00003 V=10.0 PL=0" in data


def test_a_speed_below_one_step_of_the_unit_is_refused_in_that_unit():
    planned = fx.make_program("hp6")
    motions = list(planned.motions)
    motions[3] = dataclasses.replace(motions[3], speed_m_s=0.00003)  # 0.03 mm/s = 0.18 cm/min, below 0.1 mm/s
    planned = dataclasses.replace(planned, motions=tuple(motions))
    assert b"V=0.2 " in job(planned, speed_unit="cm/min")  # writable in cm/min
    with pytest.raises(EmitError, match=r"0\.03 mm/s is below the 0\.1 mm/s"):
        job(planned)


def test_the_loader_refuses_a_unit_it_does_not_know(tmp_path):
    from compiler.cell import default_cell_path

    path = tmp_path / "cell.toml"
    path.write_text(default_cell_path("hp6").read_text() + '\n[targets.inform]\nspeed_unit = "m/s"\n')
    with pytest.raises(CellError, match=r"targets\.inform\.speed_unit.*'m/s' is not one of 'mm/s', 'cm/min'"):
        cad2robot.load_cell("hp6", path)


def test_the_checker_refuses_a_job_that_does_not_name_its_unit():
    text = job(fx.make_program("hp6")).decode("ascii")
    broken = text.replace("'V= unit: mm/s (check pendant)\r\n", "")
    assert any("V= unit" in e for e in jbi_check.check(broken.encode("ascii")))


# ------------------------------------------------------------------ 3. continuous welds, zones


def planned_sample(sample: str, robot: str, monkeypatch):
    import update_golden as ug

    monkeypatch.chdir(ug.REPO)
    return ug.planned(sample, robot)


def test_a_weld_with_a_zone_never_stops_with_the_arc_on(monkeypatch):
    """The spline seam (label zone 1 mm, narrower than PL1): 51 weld steps, none a stop but the last."""
    planned = planned_sample("spline_seam", "hp6", monkeypatch)
    _, moves, _ = readback.read_jbi(job(planned))
    assert len(moves) == len(planned.motions)
    welds = [(motion, move) for motion, move in zip(planned.motions, moves) if motion.arc_on]
    assert len(welds) > 40
    for n, (motion, move) in enumerate(welds):
        assert move.lit
        last = n == len(welds) - 1
        if last or motion.zone_m == 0:
            assert move.zone == "PL=0"  # the arc goes out here, or the label asks for fine
        else:
            assert move.zone != "PL=0", (n, motion.zone_m)
    # the same seam in RAPID flies by with the label's zone: z1 on the same steps
    (rapid,) = registry.get_target("rapid").emit(planned_sample("spline_seam", "irb140", monkeypatch)).values()
    _, rapid_moves, _ = readback.read_rapid(rapid)
    assert [m.zone for m in rapid_moves if m.lit][:-1] == ["z1"] * (len(welds) - 1)


def test_a_five_mm_zone_where_the_weld_values_change_keeps_the_arc_moving():
    planned = fx.make_program("hp6")
    motions = list(planned.motions)
    motions[3] = dataclasses.replace(motions[3], zone_m=0.005)  # weld ends where ARCSET gives new values
    data = job(dataclasses.replace(planned, motions=tuple(motions)))
    lines = data.decode("ascii").split("\r\n")
    at = lines.index("ARCSET AC=160 AV=22.0")
    assert [line for line in lines[:at] if line.startswith("MOVL")][-1] == "MOVL C00003 V=10.0 PL=1"
    # the circle's start and circle point are passed, not stopped at, with the arc on
    assert [line for line in lines if line.startswith("MOVC")] == [
        "MOVC C00004 V=8.0 PL=1", "MOVC C00005 V=8.0 PL=1", "MOVC C00006 V=8.0 PL=0"]
    # an air move with the same 5 mm zone still stops (narrower than PL1's 12.5 mm)
    assert "MOVJ C00000 VJ=50.00 PL=0" in lines


def test_the_cells_pl_table_sets_the_weld_levels():
    planned = fx.make_program("hp6")
    motions = list(planned.motions)
    motions[3] = dataclasses.replace(motions[3], zone_m=0.030)
    planned = dataclasses.replace(planned, motions=tuple(motions))
    assert b"MOVL C00003 V=10.0 PL=2\r\n" in job(planned)  # default: 25 mm is PL2
    assert b"MOVL C00003 V=10.0 PL=5\r\n" in job(planned, pl_mm=(2, 4, 8, 16, 30, 60, 120, 240))


@pytest.mark.parametrize("target", ["inform", "rapid", "arla"])
def test_a_zone_wider_than_the_cap_or_the_moves_is_refused_with_its_place(target):
    from postprocessors.errors import ZoneError

    robot = {"inform": "hp6", "rapid": "irb140", "arla": "irb1500"}[target]
    planned = fx.make_program(robot)
    motions = list(planned.motions)
    motions[5] = dataclasses.replace(motions[5], zone_m=1000.0)  # the escape: 1,000,000 mm
    with pytest.raises(ZoneError) as caught:
        registry.get_target(target).emit(dataclasses.replace(planned, motions=tuple(motions)))
    error = caught.value
    assert error.exit_code == 2 and error.file == "samples/book_weld.dxf"
    assert "zone 1000000 mm is wider than the 200 mm" in str(error) and "layer 'WELD 1 0 0 0 100 50'" in str(error)
    # a zone inside the cap but wider than a move next to its point: the transit to p0 (home before, p1 after)
    motions = list(planned.motions)
    home, p0, p1 = (m_to_mm(np.asarray(motions[n].target.pose)[:3, 3]) for n in range(3))
    tightest = min(float(np.linalg.norm(p0 - home)), float(np.linalg.norm(p1 - p0)))
    assert tightest < 199.0
    motions[1] = dataclasses.replace(motions[1], zone_m=(tightest + 0.5) / 1000.0)
    with pytest.raises(ZoneError, match="motion 2 .*is wider than (its own move|the .* mm to the next target)"):
        registry.get_target(target).emit(dataclasses.replace(planned, motions=tuple(motions)))
    motions[1] = dataclasses.replace(motions[1], zone_m=(tightest - 0.5) / 1000.0)
    assert registry.get_target(target).emit(dataclasses.replace(planned, motions=tuple(motions)))


def test_the_cli_refuses_a_huge_zone_with_status_2(monkeypatch, tmp_path, capsys):
    import importlib

    from cad2robot import cli

    planner = importlib.import_module("compiler.planner")

    def plan(program, cell, progress=None):
        planned = fx.make_program(cell.robot.name)
        motions = list(planned.motions)
        motions[5] = dataclasses.replace(motions[5], zone_m=1000.0)
        return dataclasses.replace(planned, motions=tuple(motions))

    monkeypatch.setattr(planner, "plan", plan)
    sample = str(fx.__file__).rsplit("/", 2)[0] + "/samples/book_linear_weld.dxf"
    assert cli.main(["compile", sample, "--robot", "hp6", "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "zone 1000000 mm" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


# ------------------------------------------------------------------ 8. one position variable per step


@pytest.mark.parametrize("sample", ["book_linear_weld", "tilted_arc_seam", "box_frame_fillets"])
def test_every_step_has_its_own_position_variable(sample, monkeypatch):
    planned = planned_sample(sample, "hp6", monkeypatch)
    data = job(planned)  # the checker refuses a variable used by two steps, or one no step uses
    parsed, _ = jbi_check.parse(data)
    steps = [line.split()[1] for _, line in parsed.instructions if line.startswith("MOV")]
    assert len(steps) == len(set(steps)) == len(parsed.positions) == parsed.npos[0]
    assert steps == [f"C{i:05d}" for i in range(len(steps))]  # numbered in program order
    # home at the start and at the end: two variables, one position
    first, last = steps[0], steps[-1]
    assert first != last and parsed.positions[int(first[1:])] == parsed.positions[int(last[1:])]
    # and the positions still are the plan's (read back independently)
    from test_post_emitters import assert_matches_plan

    assert_matches_plan(planned, "inform", data)
