"""RAPID programs that are safe to restart: the arc output is reset first and put out by the error handler.

Read with rapidchecker (tests/test_post_emitters.rapid_errors) and by hand: which statement runs where.
"""

from __future__ import annotations

import dataclasses
import re

import pytest

import post_fixtures as fx
from compiler.program import ArcControl
from postprocessors import registry
from test_post_emitters import emit, rapid_errors


def procedure(text: str, name: str | None = None) -> list[str]:
    """The statements of a procedure (the first of the module when `name` is None), comments left out."""
    start = text.index(f"PROC {name}(") if name else text.index("\n  PROC ") + 1
    body = text[start:text.index("ENDPROC", start)]
    return [line.strip() for line in body.splitlines()[1:] if line.strip() and not line.strip().startswith("!")]


@pytest.mark.parametrize("target", ["rapid", "rapid-s4c"])
def test_the_io_arc_is_reset_first_and_put_out_by_the_error_handler(target):
    planned = fx.make_program("irb1400")
    data = emit(planned, target)
    assert rapid_errors(data, s4c=target == "rapid-s4c") == []
    text = data.decode("latin-1")
    body = procedure(text)
    moves = [n for n, s in enumerate(body) if s.startswith("Move")]
    # the arc output is set to 0 before the first motion
    assert body.index("weld_off;") < moves[0]
    # the handler is the end of the procedure: arc off, then the error goes on as it came
    assert body[-3:] == ["ERROR", "weld_off;", "RAISE;"]
    assert body.count("ERROR") == 1 and max(moves) < body.index("ERROR")
    # weld_off is what switches the arc output the cell names to 0
    assert procedure(text, "weld_off") == ["SetDO doArcOn, 0;"]
    # the time-out of the arc-established wait raises an error inside weld_on: it has no handler of
    # its own, so the error reaches the handler above
    assert "ERROR" not in procedure(text, "weld_on")
    assert any(s.startswith("WaitDI diArcEst, 1\\MaxTime:=") for s in procedure(text, "weld_on"))


def test_rapidchecker_refuses_a_broken_handler():
    text = emit(fx.make_program("irb1400"), "rapid").decode("latin-1")
    assert rapid_errors(text.replace("    RAISE;\n", "    RAISE\n").encode("latin-1")) != []


@pytest.mark.parametrize("simulate,flavour", [(True, "io"), (False, "arcware")])
def test_no_arc_output_no_handler(simulate, flavour):
    """A simulation has no arc to reset; Arcware's own instructions carry and supervise the arc."""
    data = emit(fx.make_program("irb1400", arc=ArcControl(flavour=flavour)), "rapid", simulate)
    assert rapid_errors(data) == []
    text = data.decode("latin-1")
    assert "ERROR" not in procedure(text) and "weld_off" not in text and "SetDO" not in text


def test_a_program_without_a_weld_has_no_handler():
    planned = fx.make_program("irb1400")
    motions = tuple(dataclasses.replace(m, arc_on=False) for m in planned.motions)
    text = emit(dataclasses.replace(planned, motions=motions), "rapid").decode("latin-1")
    assert "ERROR" not in text and "weld_off" not in text


def test_arla_resets_the_arc_output_before_the_first_motion():
    text = emit(fx.make_program("irb1500"), "arla").decode("ascii")
    main = text[text.index("main;"):]
    assert main.index("  DO8 = 0;") < main.index("  move ")


# ------------------------------------------------------------------ joint moves at the planned share


def overrides_at_each_move(text: str) -> list[tuple[str, float]]:
    """(instruction, VelSet override in force) for every move of the program's procedure."""
    current = 100.0
    out = []
    for statement in procedure(text):
        if statement.startswith("VelSet "):
            current = float(statement[len("VelSet "):].split(",")[0])
        elif statement.split()[0] in ("MoveAbsJ", "MoveJ", "MoveL", "MoveC") or statement.startswith("Arc"):
            out.append((statement.split()[0], current))
    return out, current


@pytest.mark.parametrize("flavour", ["io", "arcware"])
def test_joint_moves_run_at_the_planned_share_and_welds_at_their_own_speed(flavour):
    planned = fx.make_program("irb1400", arc=ArcControl(flavour=flavour))  # joint moves planned at 50 %
    data = emit(planned, "rapid")
    assert rapid_errors(data) == []
    moves, last = overrides_at_each_move(data.decode("latin-1"))
    assert len(moves) >= len(planned.motions)
    for instruction, override in moves:
        expected = 50.0 if instruction in ("MoveAbsJ", "MoveJ") else 100.0
        assert override == expected, (instruction, override)
    assert last == 100.0  # a program that follows runs at its own speeds


def test_the_cells_ratio_is_the_share_when_a_move_has_none():
    planned = fx.make_program("irb140")
    motions = tuple(dataclasses.replace(m, joint_speed_fraction=None) for m in planned.motions)
    settings = dataclasses.replace(planned.cell.settings, joint_move_speed_ratio=0.25)
    cell = dataclasses.replace(planned.cell, settings=settings)
    data = emit(dataclasses.replace(planned, motions=motions, cell=cell), "rapid")
    moves, _ = overrides_at_each_move(data.decode("latin-1"))
    assert {o for i, o in moves if i in ("MoveAbsJ", "MoveJ")} == {25.0}
    assert {o for i, o in moves if i in ("MoveL", "MoveC")} == {100.0}
    assert "VelSet 25, 5000;" in data.decode("latin-1")


def test_at_the_full_share_no_override_is_written():
    planned = fx.make_program("irb140")
    motions = tuple(dataclasses.replace(m, joint_speed_fraction=1.0 if m.joint_speed_fraction else None)
                    for m in planned.motions)
    assert b"VelSet" not in emit(dataclasses.replace(planned, motions=motions), "rapid")
