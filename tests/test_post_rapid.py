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
    # weld_off disconnects the arc supervision, then switches the arc output the cell names to 0
    assert procedure(text, "weld_off") == ["IDelete arc_lost_int;", "SetDO doArcOn, 0;"]
    # the time-out of the arc-established wait raises an error inside weld_on: its own handler puts
    # the arc out and passes the error on to the handler above
    weld_on = procedure(text, "weld_on")
    assert any(s.startswith("WaitDI diArcEst, 1\\MaxTime:=") for s in weld_on)
    assert weld_on[-3:] == ["ERROR", "SetDO doArcOn, 0;", "RAISE;"]


def test_rapidchecker_refuses_a_broken_handler():
    text = emit(fx.make_program("irb1400"), "rapid").decode("latin-1")
    assert rapid_errors(text.replace("    RAISE;\n", "    RAISE\n").encode("latin-1")) != []


@pytest.mark.parametrize("simulate,flavour", [(True, "io"), (False, "arcware")])
def test_no_arc_output_no_handler(simulate, flavour):
    """A simulation has no arc to reset; Arcware's own instructions carry and supervise the arc."""
    data = emit(fx.with_wire_feed(fx.make_program("irb1400", arc_flavour=flavour)), "rapid", simulate)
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
    planned = fx.with_wire_feed(fx.make_program("irb1400", arc_flavour=flavour))  # joints at 50 %
    data = emit(planned, "rapid")
    assert rapid_errors(data) == []
    moves, last = overrides_at_each_move(data.decode("latin-1"))
    assert len(moves) >= len(planned.motions)
    for n, (instruction, override) in enumerate(moves):
        # the first move, from wherever the robot stands, at [motion] first_move_speed_ratio (0.1)
        expected = 10.0 if n == 0 else 50.0 if instruction in ("MoveAbsJ", "MoveJ") else 100.0
        assert override == expected, (instruction, override)
    assert last == 100.0  # a program that follows runs at its own speeds


def test_the_cells_ratio_is_the_share_when_a_move_has_none():
    planned = fx.make_program("irb140")
    motions = tuple(dataclasses.replace(m, joint_speed_fraction=None) for m in planned.motions)
    settings = dataclasses.replace(planned.cell.settings, joint_move_speed_ratio=0.25)
    cell = dataclasses.replace(planned.cell, settings=settings)
    data = emit(dataclasses.replace(planned, motions=motions, cell=cell), "rapid")
    moves, _ = overrides_at_each_move(data.decode("latin-1"))
    assert moves[0] == ("MoveAbsJ", 10.0)  # the first move at first_move_speed_ratio, below 25 %
    assert {o for i, o in moves[1:] if i in ("MoveAbsJ", "MoveJ")} == {25.0}
    assert {o for i, o in moves if i in ("MoveL", "MoveC")} == {100.0}
    assert "VelSet 25, 5000;" in data.decode("latin-1")


def test_at_the_full_share_no_override_is_written():
    planned = fx.make_program("irb140")
    motions = tuple(dataclasses.replace(m, joint_speed_fraction=1.0 if m.joint_speed_fraction else None)
                    for m in planned.motions)
    settings = dataclasses.replace(planned.cell.settings, first_move_speed_ratio=1.0)
    cell = dataclasses.replace(planned.cell, settings=settings)
    assert b"VelSet" not in emit(dataclasses.replace(planned, motions=motions, cell=cell), "rapid")


# ------------------------------------------------------------------ Arcware: IRC5 only, data never 0


def test_arcware_on_the_s4c_is_refused_with_the_advice():
    from postprocessors.errors import EmitError

    planned = fx.with_wire_feed(fx.make_program("irb1400", arc_flavour="arcware"))
    with pytest.raises(EmitError) as caught:
        emit(planned, "rapid-s4c")
    error = caught.value
    assert error.exit_code == 4 and "ArcL\\On" in str(error) and 'flavour = "io"' in str(error)
    assert "--target rapid" in str(error)
    # the simulation has no arc instruction at all: it is written
    assert rapid_errors(emit(planned, "rapid-s4c", simulate=True), s4c=True) == []
    # and the IRC5 form of the same program is
    assert b"ArcLStart" in emit(planned, "rapid")


def test_arcware_refuses_a_weld_without_wire_feed_and_takes_the_schedule_from_the_cell():
    from postprocessors.errors import EmitError

    planned = fx.make_program("irb1400", arc_flavour="arcware", arc=ArcControl(schedule_base=4))
    with pytest.raises(EmitError, match="needs a wire feed") as caught:
        emit(planned, "rapid")  # the first weld's label (WELD 0 150.0 21.3 10 0) has no wire feed
    assert caught.value.file == "samples/book_weld.dxf" and "DXF line 120" in str(caught.value)
    text = emit(fx.with_wire_feed(planned, 8.5), "rapid").decode("latin-1")
    arcdata = re.findall(r"PERS welddata \w+:=\[[\d.]+,0,\[([^]]*)\]", text)
    assert [a.split(",")[:4] for a in arcdata] == [["4", "0", "21.3", "8.5"], ["5", "0", "22", "6.5"]]
    seam = re.search(r"PERS seamdata \w+:=\[0.5,0.5,\[([^]]*)\]", text).group(1)
    assert seam.split(",")[0] == "4"  # ignition with the first weld's schedule
    with pytest.raises(EmitError, match="schedule_base 0"):
        emit(fx.with_wire_feed(fx.make_program("irb1400", arc_flavour="arcware", arc=ArcControl(schedule_base=0))),
             "rapid")
