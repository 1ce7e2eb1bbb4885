"""Programs that are safe in a real cell (issue 26), read back from every golden program of every sample.

RAPID modules are read by tests/checkers/rapid_scope.py (the kernel's scope rules), INFORM jobs by jbi_check, ARLA by
arla_check: names that cannot clash, the arc out on every stop, every output set at every arc start, the first move slow.
"""

from __future__ import annotations

import re

import pytest

import post_fixtures as fx
import update_golden as ug
from checkers import arla_check, jbi_check, rapid_scope
from cad2robot.core.units import m_to_mm
from postprocessors import registry

CASES = [case for case in ug.cases() if case.folder.is_dir()]
RAPID_CASES = [case for case in CASES if case.target.startswith("rapid")]


def shipped_cell(robot: str):
    from cad2robot.api import load_cell

    return load_cell(robot)


def program_and_others(case) -> tuple[str, bytes, dict[str, bytes]]:
    """The program file of a golden case, and the other files beside it."""
    files = {p.name: p.read_bytes() for p in sorted(case.folder.iterdir())}
    name = next(n for n in files if n != "ARCSTOP.sys")
    return name, files.pop(name), files


def statements(module: rapid_scope.Module, routine: str) -> list[str]:
    return [s for s in module.routines[routine] if s]


def error_handler(body: list[str]) -> list[str]:
    """The statements of a routine's ERROR section (empty when it has none)."""
    return body[body.index("ERROR") + 1:] if "ERROR" in body else []


# ------------------------------------------------------------------ RAPID: names and the arc on every stop


@pytest.mark.parametrize("case", RAPID_CASES, ids=lambda c: c.id)
def test_every_rapid_name_but_the_entry_routine_is_local(case):
    _, data, _ = program_and_others(case)
    module = rapid_scope.read_module(data)
    program = module.name.removeprefix("MOD_")
    entry = {program} | ({"main"} if case.target == "rapid-s4c" else set())
    global_names = {d.name for d in module.declarations if d.scope != "local"}
    assert global_names == entry, global_names
    assert any(d.kind in ("CONST", "PERS") for d in module.declarations)  # data there is, all of it LOCAL
    if case.target == "rapid-s4c":  # opening the .prg replaces the task's program: it brings its main
        assert statements(module, "main") == [f"{program};"]


@pytest.mark.parametrize("case", RAPID_CASES, ids=lambda c: c.id)
def test_the_arc_goes_out_on_every_stop_and_is_supervised_while_it_burns(case):
    _, data, others = program_and_others(case)
    module = rapid_scope.read_module(data)
    arc = shipped_cell(case.robot).arc
    off = f"SetDO {arc.arc_on_output}, 0;"
    if "weld_on" not in module.routines:  # a simulation (or Arcware): no arc output is ever set
        assert case.simulate and not others and "SetDO" not in data.decode("latin-1")
        return
    # operator, safety and emergency stops run no ERROR handler: the cell's event routine of STOP,
    # QSTOP and RESET puts the arc out (the module beside the program, documented in its comments)
    stop = rapid_scope.read_module(others["ARCSTOP.sys"])
    assert stop.options == ("SYSMODULE",) and stop.globals() == {"ARCSTOP", "ARC_STOP_EVENT"}
    assert statements(stop, "arc_stop_event") == [off]
    text = others["ARCSTOP.sys"].decode("latin-1")
    assert all(event in text for event in ("STOP", "QSTOP", "RESET")) and "Event Routine" in text
    # an execution error anywhere puts the arc out before it stops the program
    program = module.name.removeprefix("MOD_")
    assert error_handler(statements(module, program)) == ["weld_off;", "RAISE;"]
    assert statements(module, "weld_off")[-1] == off
    # every wait has a time-out, and the routine that waits has a handler that puts the arc out
    for name, body in module.routines.items():
        waits = [s for s in body if s.startswith("WaitDI") or s.startswith("WaitUntil")]
        for wait in waits:
            assert "\\MaxTime:=" in wait, (name, wait)
            handler = error_handler(body)
            assert off in handler and handler[-1] == "RAISE;", (name, handler)
    weld_on = statements(module, "weld_on")
    assert sum(s.startswith("WaitDI") for s in weld_on) == 1
    # once the arc is established, its input's drop interrupts the weld: a TRAP stops robot and arc
    at = next(n for n, s in enumerate(weld_on) if s.startswith("WaitDI"))
    assert weld_on[at + 1:at + 4] == ["IDelete arc_lost_int;", "CONNECT arc_lost_int WITH arc_lost;",
                                      f"ISignalDI {arc.arc_ok_input}, 0, arc_lost_int;"]
    trap = statements(module, "arc_lost")
    assert [d.kind for d in module.declarations if d.name == "arc_lost"] == ["TRAP"]
    assert trap[0] == "StopMove;" and off in trap and trap[-1] == "EXIT;"
    assert [(d.kind, d.type, d.scope) for d in module.declarations if d.name == "arc_lost_int"] == \
        [("VAR", "intnum", "local")]


def two_part_programs(target: str, **options) -> tuple[list[bytes], bytes]:
    """Two different part programs and their simulations, as a task would load them, and the cell's ARCSTOP.sys."""
    modules, stop = [], None
    for name, wire_feed in (("part_a", 7.0), ("part_b", 9.0)):
        planned = fx.with_wire_feed(fx.make_program("irb1400", name=name, source_file=f"samples/{name}.dxf"), wire_feed)
        for simulate in (False, True):
            files = registry.get_target(target).emit(planned, simulate=simulate, **options)
            modules += [data for file, data in files.items() if file != "ARCSTOP.sys"]
            stop = files.get("ARCSTOP.sys", stop)
    return modules, stop


# what a cell's own modules already declare, globally, by the common names (issue 26)
CELL_MODULE = b"""MODULE CellData
  PERS tooldata torch:=[TRUE,[[0,0,100],[1,0,0,0]],[1,[0,0,50],[1,0,0,0],0,0,0]];
  PERS wobjdata wobjTable:=[FALSE,TRUE,"",[[0,0,0],[1,0,0,0]],[[0,0,0],[1,0,0,0]]];
  CONST robtarget p1:=[[0,0,0],[1,0,0,0],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST speeddata sp1000:=[1000,500,5000,1000];
  PROC weld_on()
  ENDPROC
  PROC weld_off()
  ENDPROC
ENDMODULE
"""


@pytest.mark.parametrize("target,options", [("rapid", {}), ("rapid-s4c", {"main": False})])
def test_two_part_programs_and_their_simulations_share_no_global_name_in_one_task(target, options):
    programs, stop = two_part_programs(target, **options)
    modules = [rapid_scope.read_module(data) for data in programs]
    assert len({m.name for m in modules}) == 4
    # the fixtures' torch is named "torch", as the cell module's global tooldata: hidden, no clash
    assert all(any(d.name == "torch" and d.scope == "local" for d in m.declarations) for m in modules)
    task = modules + [rapid_scope.read_module(CELL_MODULE), rapid_scope.read_module(stop)]
    assert rapid_scope.clashes(task) == {}
    # the reader is no rubber stamp: the same program twice, or one global name in two, is a clash
    assert rapid_scope.clashes([modules[0], rapid_scope.read_module(programs[0])])
    broken = [rapid_scope.read_module(data.replace(b"LOCAL CONST robtarget p1:", b"CONST robtarget p1:"))
              for data in (programs[0], programs[2])]
    assert set(rapid_scope.clashes(broken)) == {"P1"}


def test_two_s4c_programs_with_their_main_are_never_one_task():
    """Opening a .prg replaces the task's program: each brings its main, and two of them clash on it only."""
    programs, _ = two_part_programs("rapid-s4c")
    assert rapid_scope.clashes([rapid_scope.read_module(data) for data in programs]) == {
        "MAIN": [rapid_scope.read_module(data).name for data in programs]}


# ------------------------------------------------------------------ every output on every seam


@pytest.mark.parametrize("case", [c for c in CASES if not c.simulate], ids=lambda c: c.id)
def test_every_arc_start_sets_current_voltage_and_wire_feed(case):
    _, data, _ = program_and_others(case)
    cell = shipped_cell(case.robot)
    arc = cell.arc
    if case.target.startswith("rapid"):
        module = rapid_scope.read_module(data)
        program = statements(module, module.name.removeprefix("MOD_"))
        starts = [s for s in program if s.startswith("weld_on ")]
        assert starts
        for start in starts:  # current, voltage, wire feed: three numbers, the wire feed 0 when unlabelled
            assert re.fullmatch(r"weld_on -?[\d.]+, -?[\d.]+, [\d.]+;", start), start
        weld_on = statements(module, "weld_on")
        # every output written unconditionally, from the arguments
        for output, argument in ((arc.current_output, "current_a"), (arc.voltage_output, "voltage_v"),
                                 (arc.wire_feed_output, "wire_feed_m_min")):
            assert f"SetAO {output}, {argument};" in weld_on
        assert not any(s.startswith("IF") for s in weld_on)
        # a change of values along a weld writes all three outputs too
        outputs = [s.split(",")[0].split()[1] for s in program if s.startswith("SetAO")]
        assert outputs == [arc.current_output, arc.voltage_output, arc.wire_feed_output] * (len(outputs) // 3)
    elif case.target == "inform":
        # ARCON / ARCSET carry the current and the voltage; the NX100's arc instructions have no
        # wire-feed tag (the power source sets it from the current command: docs/postprocessors.md)
        job, errors = jbi_check.parse(data)
        assert errors == []
        arcs = [line for _, line in job.instructions if line.split()[0] in ("ARCON", "ARCSET")]
        assert arcs and all(re.fullmatch(r"ARC(ON|SET) AC=\d+ AV=[\d.]+", line) for line in arcs), arcs
    else:
        # the S3 selects every value at once: all four schedule outputs before each arc start
        prog, errors = arla_check.parse(data)
        assert errors == []
        written = set()
        starts = 0
        for _, kind, fields in prog.statements:
            if kind != "do":
                continue
            if fields[0] == 8 and fields[1] == 1:
                assert written == {9, 10, 11, 12}
                starts += 1
            elif fields[0] == 8:
                written = set()
            else:
                written.add(fields[0])
        assert starts


# ------------------------------------------------------------------ a safe first move


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_the_first_motion_runs_at_the_cells_reduced_speed(case):
    from compiler.motion.motions import JOINT_MOVE_TCP_SPEED_M_S

    _, data, _ = program_and_others(case)
    settings = shipped_cell(case.robot).settings
    share = min(settings.first_move_speed_ratio, settings.joint_move_speed_ratio)
    assert share == pytest.approx(0.1)  # the shipped cells keep the default
    if case.target.startswith("rapid"):
        module = rapid_scope.read_module(data)
        program = statements(module, module.name.removeprefix("MOD_"))
        first = next(n for n, s in enumerate(program) if s.startswith(("Move", "Arc")))
        assert program[first].startswith("MoveAbsJ ")
        overrides = [s for s in program[:first] if s.startswith("VelSet ")]
        assert overrides and float(overrides[-1].split()[1].rstrip(",")) == pytest.approx(100 * share)
        # and back to the planned share before the next move
        second = next(n for n, s in enumerate(program) if n > first and s.startswith(("Move", "Arc")))
        assert any(s.startswith("VelSet ") for s in program[first + 1:second])
    elif case.target == "inform":
        moves = [line for line in data.decode("ascii").split("\r\n") if line.startswith("MOV")]
        assert re.fullmatch(r"MOVJ C00000 VJ=([\d.]+) PL=0", moves[0])
        assert float(moves[0].split("VJ=")[1].split()[0]) == pytest.approx(100 * share, abs=0.005)
    else:
        prog, errors = arla_check.parse(data)
        assert errors == []
        moves = [fields for _, kind, fields in prog.statements if kind == "move"]
        point, how, _, speed, _ = moves[0]
        assert how == "joint" and point == "HOME"
        planned = m_to_mm(JOINT_MOVE_TCP_SPEED_M_S) * share / settings.joint_move_speed_ratio
        assert float(speed) == pytest.approx(planned, abs=0.05)


# ------------------------------------------------------------------ ARLA: no stop handler, so the cell's wiring


def test_an_arla_program_that_lights_the_arc_needs_the_cells_word_that_its_wiring_cuts_it():
    import dataclasses

    from postprocessors.errors import SettingError

    planned = fx.make_program("irb1500")
    unwired = dataclasses.replace(planned, cell=dataclasses.replace(planned.cell, targets={}))
    with pytest.raises(SettingError, match=r"no stop or error handler.*arc_stop") as caught:
        registry.get_target("arla").emit(unwired)
    assert caught.value.exit_code == 2 and 'arc_stop = "wired"' in caught.value.hint
    # the simulation lights nothing: written without it; with it, every wait has its time-out
    simulation = next(iter(registry.get_target("arla").emit(unwired, simulate=True).values()))
    assert arla_check.check(simulation) == [] and b"DO8 = 1" not in simulation
    data = next(iter(registry.get_target("arla").emit(planned).values()))
    prog, errors = arla_check.parse(data)
    waits = [fields for _, kind, fields in prog.statements if kind == "wait"]
    assert errors == [] and waits == [(8, 1, 2)]  # one run of welds: one arc start
    assert arla_check.check(data.replace(b"wait DI8 = 1 timeout 2;", b"wait DI8 = 1;")) != []


# ------------------------------------------------------------------ INFORM: the controller generation's own limits


@pytest.mark.parametrize("controller,fields", [("NX100", 6), ("DX100", 24), ("DX200", None), ("YRC1000", None)])
def test_rconf_has_the_field_count_of_the_controller_generation(controller, fields):
    import dataclasses

    from postprocessors.errors import EmitError

    planned = fx.make_program("hp6")
    robot = dataclasses.replace(planned.robot, controller=controller)
    planned = dataclasses.replace(planned, robot=robot, cell=dataclasses.replace(planned.cell, robot=robot))
    if fields is None:  # no manual at hand for its count: refused, not guessed
        with pytest.raises(EmitError, match=rf"controller '{controller}': the number of ///RCONF fields"):
            registry.get_target("inform").emit(planned)
        return
    data = next(iter(registry.get_target("inform").emit(planned).values())).decode("ascii")
    rconfs = [line for line in data.split("\r\n") if line.startswith("///RCONF ")]
    assert rconfs and all(len(line.split()[1].split(",")) == fields for line in rconfs)
    # the six flags the oracle works out, then zeros
    from support import config_oracle

    first = rconfs[0].split()[1].split(",")
    assert tuple(int(v) for v in first[:6]) == config_oracle.rconf(planned.robot, planned.motions[0].target.q)[:6]
    assert set(first[6:]) <= {"0"}


@pytest.mark.parametrize("key", ["user_frame", "tool_number"])
def test_frame_and_tool_numbers_are_held_to_the_nx100s_range(tmp_path, key):
    import cad2robot
    from compiler.cell.loader import default_cell_path
    from compiler.errors import CellError

    shipped = default_cell_path("hp6").read_text(encoding="utf-8")
    for value, ok in ((23, True), (24, False), (64, False)):
        path = tmp_path / f"{key}{value}.toml"
        path.write_text(shipped.replace("[targets.inform]\n", f"[targets.inform]\n{key} = {value}\n"), encoding="utf-8")
        if ok:
            assert cad2robot.load_cell("hp6", path).target_settings("inform")[key] == value
        else:
            with pytest.raises(CellError, match=rf"targets\.inform\.{key}"):
                cad2robot.load_cell("hp6", path)
