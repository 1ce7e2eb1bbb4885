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
        # the unit the fixtures' cell states, unless the test gives another
        cell = dataclasses.replace(planned.cell, targets={"inform": {"speed_unit": "mm/s", **settings}})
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


def test_a_job_with_a_v_and_no_unit_in_the_cell_is_refused_with_the_advice(tmp_path, capsys):
    from compiler.cell.loader import default_cell_path
    from cad2robot import cli
    from postprocessors.errors import SettingError

    planned = fx.make_program("hp6")
    planned = dataclasses.replace(planned, cell=dataclasses.replace(planned.cell, targets={}))
    with pytest.raises(SettingError, match=r"linear-speed unit.*speed_unit = \"mm/s\"") as caught:
        registry.get_target("inform").emit(planned)
    assert caught.value.exit_code == 2
    # the shipped cell states it, with the pendant to check; without it the CLI refuses, exit 2, nothing written
    shipped = default_cell_path("hp6").read_text()
    assert '[targets.inform]\n' in shipped and 'speed_unit = "mm/s"' in shipped and "PENDANT" in shipped
    path = tmp_path / "cell.toml"
    path.write_text(shipped.replace('speed_unit = "mm/s"\n', ""))
    sample = str(fx.__file__).rsplit("/", 2)[0] + "/samples/book_linear_weld.dxf"
    assert cli.main(["compile", sample, "--robot", "hp6", "--cell", str(path), "-o", str(tmp_path / "out")]) == 2
    assert "speed_unit" in capsys.readouterr().err and not (tmp_path / "out").exists()


def test_a_speed_below_one_step_of_the_unit_is_refused_in_that_unit():
    planned = fx.make_program("hp6")
    motions = list(planned.motions)
    motions[3] = dataclasses.replace(motions[3], speed_m_s=0.00003)  # 0.03 mm/s = 0.18 cm/min, below 0.1 mm/s
    planned = dataclasses.replace(planned, motions=tuple(motions))
    assert b"V=0.2 " in job(planned, speed_unit="cm/min")  # writable in cm/min
    with pytest.raises(EmitError, match=r"0\.03 mm/s is below the 0\.1 mm/s"):
        job(planned)


def test_the_loader_refuses_a_unit_it_does_not_know(tmp_path):
    from compiler.cell.loader import default_cell_path

    path = tmp_path / "cell.toml"
    path.write_text(default_cell_path("hp6").read_text().replace('speed_unit = "mm/s"', 'speed_unit = "m/s"'))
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
    rapid = next(iter(registry.get_target("rapid").emit(planned_sample("spline_seam", "irb140", monkeypatch)).values()))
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
    assert "MOVJ C00008 VJ=50.00 PL=0" in lines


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


# ------------------------------------------------------------------ 2. standard (pulse) jobs

# made-up pulse data for the tests (a real cell reads them off its controller): pulses per degree with
# a sign (direction) and the count at 0 deg, per axis S, L, U, R, B, T
PPD = (1000.0, -1100.0, 1200.5, 800.0, 900.0, 500.0)
ZERO = (0.0, 100.0, -200.0, 0.0, 50.0, 12.0)
PULSE_DATA = {"pulses_per_deg": PPD, "zero_pulse": ZERO}


def by_hand(q_rad) -> tuple[int, ...]:
    return tuple(int(round(z + k * float(np.degrees(a)))) for z, k, a in zip(ZERO, PPD, q_rad))


def test_a_standard_job_writes_every_step_in_pulses_from_the_planned_joints():
    planned = fx.make_program("hp6")
    data = job(planned, job="standard", **PULSE_DATA)
    text = data.decode("ascii")
    lines = text.split("\r\n")
    assert lines[4:7] == ["///TOOL 1", "///POSTYPE PULSE", "///PULSE"]
    assert "///RECTAN" not in text and "///RCONF" not in text and "///USER" not in text
    assert "///ATTR SC,RW\r\n///GROUP1 RB1\r\n" in text and "RJ" not in text and "////FRAME" not in text
    parsed, _ = jbi_check.parse(data)
    assert parsed.positions == {} and len(parsed.pulses) == parsed.npos[0]
    # each step's pulses, by hand from the planned joints of the point it goes to
    steps = [line.split()[1] for _, line in parsed.instructions if line.startswith("MOV")]
    expected = []
    for motion in planned.motions:
        if motion.kind.value == "circular":
            expected += [None, motion.via, motion.target]  # the arc's start: the target before
        else:
            expected.append(motion.target)
    assert len(steps) == len(expected)
    for n, (step, target) in enumerate(zip(steps, expected)):
        target = target if target is not None else expected[n - 1]
        assert parsed.pulses[int(step[1:])] == by_hand(target.q)
    # and read back independently: joint angles within half a pulse of the plan
    points, moves, _ = readback.read_jbi(data, PPD, ZERO)
    for motion, move in zip(planned.motions, moves):
        read = points[move.points[-1]].joints_deg
        assert np.all(np.abs(read - np.degrees(motion.target.q)) <= 0.5 / np.abs(PPD) + 1e-9)


def test_a_standard_job_without_pulse_data_is_refused_with_the_advice():
    planned = fx.make_program("hp6")
    for partial in ({}, {"pulses_per_deg": PPD}, {"zero_pulse": ZERO}):
        with pytest.raises(EmitError, match="no pulse data") as caught:
            job(planned, job="standard", **partial)
        assert caught.value.exit_code == 4
        assert "pulses_per_deg" in str(caught.value) and "read off" in str(caught.value)


def test_a_relative_job_writes_home_in_pulses_when_the_cell_gives_them():
    planned = fx.make_program("hp6")
    data = job(planned, **PULSE_DATA)
    parsed, _ = jbi_check.parse(data)
    steps = [line.split()[1] for _, line in parsed.instructions if line.startswith("MOV")]
    home = planned.motions[0].target
    assert set(parsed.pulses) == {int(steps[0][1:]), int(steps[-1][1:])}  # the two home moves
    assert parsed.pulses[int(steps[0][1:])] == parsed.pulses[int(steps[-1][1:])] == by_hand(home.q)
    assert len(parsed.positions) == len(steps) - 2
    text = data.decode("ascii")
    assert "///ATTR SC,RW,RJ\r\n////FRAME USER 1\r\n" in text
    # after the pulse block the user-frame block is opened again, RCONF with it
    lines = text.split("\r\n")
    at = lines.index(f"{steps[-1]}=" + ",".join(str(v) for v in by_hand(home.q)))
    assert lines[at - 3:at] == ["///TOOL 1", "///POSTYPE PULSE", "///PULSE"]
    assert lines[lines.index("C00001=" + text.split("C00001=")[1].split("\r\n")[0]) - 5:][:4] == [
        "///USER 1", "///TOOL 1", "///POSTYPE USER", "///RECTAN"]
    # without the data home stays an XYZ position with its RCONF (as before)
    parsed, _ = jbi_check.parse(job(planned))
    assert parsed.pulses == {}


def test_the_checker_refuses_pulses_where_xyz_belong_and_the_other_way():
    planned = fx.make_program("hp6")
    text = job(planned, job="standard", **PULSE_DATA).decode("ascii")
    assert any("not a //POS line" in e for e in  # whole pulse counts are no XYZ position
               jbi_check.check(text.replace("///POSTYPE PULSE\r\n///PULSE", "///POSTYPE USER\r\n///RECTAN")
                               .encode("ascii")))
    assert any("expected ///ATTR SC,RW" in e for e in jbi_check.check(text.replace("///ATTR SC,RW", "///ATTR SC,RW,RJ")
                                                                         .encode("ascii")))


def test_the_job_kind_and_pulse_data_are_checked_by_the_loader(tmp_path):
    from compiler.cell.loader import default_cell_path

    for extra, what in [('job = "pulse"', "'pulse' is not one of 'relative', 'standard'"),
                        ("pulses_per_deg = [1, 2, 3]", "a list of 6 numbers")]:
        path = tmp_path / "cell.toml"
        path.write_text(default_cell_path("hp6").read_text().replace("[targets.inform]\n", f"[targets.inform]\n{extra}\n"))
        with pytest.raises(CellError, match=re.escape(what)):
            cad2robot.load_cell("hp6", path)


def test_the_cli_writes_a_standard_job_of_a_planned_sample_or_refuses_it(tmp_path, capsys):
    from compiler.cell.loader import default_cell_path

    from cad2robot import cli

    sample = str(fx.__file__).rsplit("/", 2)[0] + "/samples/book_linear_weld.dxf"
    path = tmp_path / "cell.toml"
    base = default_cell_path("hp6").read_text()
    path.write_text(base.replace("[targets.inform]\n", '[targets.inform]\njob = "standard"\n'))
    assert cli.main(["compile", sample, "--robot", "hp6", "--cell", str(path), "-o", str(tmp_path / "a")]) == 4
    assert "pulses_per_deg" in capsys.readouterr().err and not (tmp_path / "a").exists()
    path.write_text(base.replace("[targets.inform]\n", f'[targets.inform]\njob = "standard"\npulses_per_deg = '
                                                        f'{list(PPD)}\nzero_pulse = {list(ZERO)}\n'))
    assert cli.main(["compile", sample, "--robot", "hp6", "--cell", str(path), "-o", str(tmp_path / "b")]) == 0
    (written,) = (tmp_path / "b").iterdir()
    parsed, errors = jbi_check.parse(written.read_bytes())
    assert errors == [] and parsed.positions == {} and len(parsed.pulses) == parsed.npos[0] > 4


def test_half_the_pulse_data_is_refused_not_ignored():
    planned = fx.make_program("hp6")
    for half, missing in (({"pulses_per_deg": PPD}, "zero_pulse"), ({"zero_pulse": ZERO}, "pulses_per_deg")):
        with pytest.raises(EmitError, match=f"without {missing}"):
            job(planned, **half)
    with pytest.raises(EmitError, match="has a 0"):
        job(planned, pulses_per_deg=(1000.0, 0.0, 1.0, 1.0, 1.0, 1.0), zero_pulse=ZERO)


def test_the_job_names_the_cells_work_object_and_tool_with_their_numbers():
    planned = fx.make_program("hp6")
    cell = dataclasses.replace(planned.cell, wobj_name="wobjJig")  # the numbers: [targets.inform]'s
    data = job(dataclasses.replace(planned, cell=cell), user_frame=3, tool_number=2)
    parsed, _ = jbi_check.parse(data)
    said = " ".join(parsed.comments)
    assert "work object wobjJig (drawing origin) = user frame 3; tool torch = tool 2" in said
    assert parsed.user == 3 and parsed.tool == 2
