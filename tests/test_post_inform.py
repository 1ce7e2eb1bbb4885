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
