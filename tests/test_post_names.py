"""Program names: each target's rules, names cut to them kept apart, `--name` / `--main`, the simulation's
own name, and a folder where one drawing's program never overwrites another's.

Names are checked against regular expressions and hashes written here, not against the emitters' code.
"""

from __future__ import annotations

import hashlib
import importlib
import re
import shutil
from pathlib import Path

import pytest

import post_fixtures as fx
from cad2robot import cli
from postprocessors import registry
from postprocessors.errors import OptionError

SAMPLE = Path(__file__).parent.parent / "samples" / "book_linear_weld.dxf"

# target -> (robot, the rule as a regular expression: docs/sources.md section 7 and docs/postprocessors.md)
RULES = {
    "rapid": ("irb140", r"[A-Za-z][A-Za-z0-9_]{0,27}"),  # 32 with MOD_ before it
    "rapid-s4c": ("irb1400", r"[A-Za-z][A-Za-z0-9_]{0,11}"),  # 16 with MOD_
    "arla": ("irb1500", r"[A-Z][A-Z0-9_]{0,15}"),
    "inform": ("hp6", r"[A-Z][A-Z0-9_]{0,7}"),
}
HOSTILE = ["book_weld", "frame_rev1", "frame_rev2", "bracket_left_side_A", "bracket_left_side_B", "2nd part",
           "Ärger-Teil (neu)", "main", "a" * 80, "x", "weld_on", "___"]


def tag(text: str) -> str:
    """The 3 base-36 characters of SHA-1 the docs describe (docs/postprocessors.md, "Names")."""
    number = int.from_bytes(hashlib.sha1(text.encode("utf-8")).digest()[:8], "big")
    out = ""
    for _ in range(3):
        number, digit = divmod(number, 36)
        out += "0123456789abcdefghijklmnopqrstuvwxyz"[digit]
    return out


def program_name(target: str, data: bytes) -> str:
    text = data.decode("latin-1")
    if target.startswith("rapid"):
        module = re.search(r"^MODULE MOD_(\w+)$", text, re.M).group(1)
        assert re.search(rf"^  PROC {module}\(\)$", text, re.M)  # the procedure carries the program's name
        # the S4C+ .prg brings its own main (opening it replaces the task's program); the IRC5 module not
        assert bool(re.search(r"^  PROC main\(\)$", text, re.M)) == (target == "rapid-s4c")
        return module
    if target == "arla":
        return re.search(r"^program (\w+);$", text, re.M).group(1)
    return re.search(r"^//NAME (\w+)\r$", text, re.M).group(1)


def emit(target: str, wanted: str, **options) -> tuple[str, bytes]:
    robot, _ = RULES[target]
    planned = fx.make_program(robot, name=wanted, source_file=f"drawings/{wanted}.dxf")
    name, data = next(iter(registry.get_target(target).emit(planned, **options).items()))  # the program, first
    return name, data


@pytest.mark.parametrize("target", list(RULES))
def test_every_name_made_from_a_drawing_keeps_the_targets_rules_and_stays_apart(target):
    _, pattern = RULES[target]
    emitter = registry.get_target(target)
    seen = {}
    for wanted in HOSTILE:
        for simulate in (False, True):
            file, data = emit(target, wanted, simulate=simulate)
            name = program_name(target, data)
            assert re.fullmatch(pattern, name), (wanted, name)
            assert file == name + emitter.file_suffix
            if target.startswith("rapid"):  # the task's main and the module's own procedures
                assert name.upper() not in {"MAIN", "WELD_ON", "WELD_OFF"}
            key = name.upper()  # the controllers compare names without case
            assert key not in seen, f"{wanted!r} and {seen[key]!r} both became {name}"
            seen[key] = (wanted, simulate)


def test_names_that_meet_after_the_cut_are_told_apart_by_a_tag_of_the_whole_name():
    # INFORM keeps 8 capitals: FRAME_RE for both before; now 5 characters and the tag of the whole name
    assert emit("inform", "frame_rev1")[0] == "FRAME" + tag("frame_rev1").upper() + ".JBI"
    assert emit("inform", "frame_rev2")[0] == "FRAME" + tag("frame_rev2").upper() + ".JBI"
    assert tag("frame_rev1") != tag("frame_rev2")
    # ARLA keeps 16: bracket_left_sid for both before
    assert emit("arla", "bracket_left_side_A")[0] == "BRACKET_LEFT_" + tag("bracket_left_side_A").upper() + ".arl"
    # a name that fits is left as it is
    assert emit("rapid", "frame_rev1")[0] == "frame_rev1.mod"
    # the S4C+ keeps 8 (a DOS 8.3 file name): frame + the tag
    assert emit("rapid-s4c", "frame_rev1")[0] == "frame" + tag("frame_rev1") + ".prg"
    assert emit("rapid-s4c", "frame_r")[0] == "frame_r.prg"


def test_the_simulation_has_its_own_name_and_file():
    assert emit("rapid", "frame", simulate=True)[0] == "frame_SIM.mod"
    assert emit("arla", "bracket", simulate=True)[0] == "BRACKET_SIM.arl"
    assert emit("inform", "frame", simulate=True)[0] == "FRAME_S.JBI"  # 8 characters leave room for _S
    assert emit("inform", "frame_rev1", simulate=True)[0] == "FRA" + tag("frame_rev1").upper() + "_S.JBI"
    _, data = emit("inform", "frame", simulate=True)
    assert b"//NAME FRAME_S\r\n" in data


@pytest.mark.parametrize("target,good,bad", [
    ("rapid", "Weld_A1", ["1weld", "weld-a", "a" * 29, "main", "MoveL" + "x" * 40, "weld_on"]),
    ("rapid-s4c", "Weld_A1", ["a" * 13, "weld a"]),
    ("arla", "WELD_A1", ["weld_a1", "A" * 17, "MOVE"]),
    ("inform", "WELD_A1", ["weld_a1", "WELD_A123", "1WELD", "WELD-A"]),
])
def test_a_given_name_is_used_as_it_is_or_refused_with_the_rules(target, good, bad):
    file, data = emit(target, "drawing", name=good)
    assert program_name(target, data) == good and file.startswith(good + ".")
    for name in bad:
        with pytest.raises(OptionError) as caught:
            emit(target, "drawing", name=name)
        assert caught.value.exit_code == 2 and "--name" in str(caught.value)


def test_a_given_name_takes_the_simulation_suffix_and_must_leave_room_for_it():
    assert emit("rapid", "drawing", name="Weld_A1", simulate=True)[0] == "Weld_A1_SIM.mod"
    assert emit("inform", "drawing", name="WELD_A", simulate=True)[0] == "WELD_A_S.JBI"
    with pytest.raises(OptionError, match="_S"):
        emit("inform", "drawing", name="WELD_A1", simulate=True)


def test_main_adds_a_main_that_calls_the_program_and_only_where_there_is_one():
    from test_post_emitters import rapid_errors

    _, data = emit("rapid", "frame", main=True)
    assert rapid_errors(data) == []
    text = data.decode("latin-1")
    assert "  PROC main()\n    frame;\n  ENDPROC\n" in text
    assert text.index("  PROC frame()") < text.index("  PROC main()")
    for target in ("inform", "arla"):
        with pytest.raises(OptionError, match="--main") as caught:
            emit(target, "frame", main=True)
        assert caught.value.exit_code == 2
        with pytest.raises(OptionError, match="--no-main"):
            emit(target, "frame", main=False)
    # the S4C+ .prg brings its main unless told not to; the IRC5 module only when told to
    assert b"  PROC main()\n" in emit("rapid-s4c", "frame")[1]
    assert b"PROC main" not in emit("rapid-s4c", "frame", main=False)[1]
    assert b"PROC main" not in emit("rapid", "frame")[1]


# ------------------------------------------------------------------ one folder, several drawings


@pytest.fixture
def plan_as_drawn(monkeypatch):
    """compile plans with the hand-built program under the drawing's own name and file."""
    planner = importlib.import_module("compiler.planner")

    def plan(program, cell, progress=None):
        name = Path(program.source_file).stem
        return fx.make_program(cell.robot.name, name=name, source_file=program.source_file)

    monkeypatch.setattr(planner, "plan", plan)


def drawings(tmp_path: Path, *stems: str) -> list[str]:
    out = []
    for stem in stems:
        shutil.copy(SAMPLE, tmp_path / f"{stem}.dxf")
        out.append(str(tmp_path / f"{stem}.dxf"))
    return out


@pytest.mark.parametrize("robot", ["hp6", "irb1500", "irb1400"])
def test_two_drawings_whose_names_meet_after_the_cut_make_two_programs_in_one_folder(plan_as_drawn, tmp_path,
                                                                                    robot):
    stems = {"hp6": ("frame_rev1", "frame_rev2"), "irb1500": ("bracket_left_side_A", "bracket_left_side_B"),
             "irb1400": ("bracket_left_A", "bracket_left_B")}[robot]
    first, second = drawings(tmp_path, *stems)
    out = tmp_path / "out"
    assert cli.main(["compile", first, "--robot", robot, "-o", str(out)]) == 0
    assert cli.main(["compile", second, "--robot", robot, "-o", str(out)]) == 0
    # the two programs (and RAPID's one arc-stop module of the cell, the same for both)
    files = sorted(p for p in out.iterdir() if p.name != "ARCSTOP.sys")
    assert len(files) == 2
    texts = [f.read_bytes() for f in files]
    for stem in stems:  # each program says which drawing it is
        assert sum(stem.encode() in t for t in texts) == 1


def test_a_program_never_overwrites_another_programs_file(plan_as_drawn, tmp_path, capsys):
    first, second = drawings(tmp_path, "frame_rev1", "frame_rev2")
    out = tmp_path / "out"
    assert cli.main(["compile", first, "--robot", "hp6", "-o", str(out), "--name", "FRAME"]) == 0
    before = (out / "FRAME.JBI").read_bytes()
    capsys.readouterr()
    assert cli.main(["compile", second, "--robot", "hp6", "-o", str(out), "--name", "FRAME"]) == 2
    err = capsys.readouterr().err
    assert "FRAME.JBI already holds another cad2robot program" in err and "--name" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert (out / "FRAME.JBI").read_bytes() == before and sorted(p.name for p in out.iterdir()) == ["FRAME.JBI"]
    # the same drawing compiled again replaces its own program
    assert cli.main(["compile", first, "--robot", "hp6", "-o", str(out), "--name", "FRAME"]) == 0
    # a file cad2robot did not write is left alone too
    (out / "OTHER.JBI").write_bytes(b"/JOB\r\n//NAME OTHER\r\n")
    assert cli.main(["compile", first, "--robot", "hp6", "-o", str(out), "--name", "OTHER"]) == 2
    assert "did not write" in capsys.readouterr().err
    assert (out / "OTHER.JBI").read_bytes() == b"/JOB\r\n//NAME OTHER\r\n"


def test_the_simulation_and_the_real_program_share_a_folder(plan_as_drawn, tmp_path):
    (drawing,) = drawings(tmp_path, "frame_rev1")
    out = tmp_path / "out"
    assert cli.main(["compile", drawing, "--robot", "irb140", "-o", str(out)]) == 0
    assert cli.main(["compile", drawing, "--robot", "irb140", "-o", str(out), "--simulate"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["ARCSTOP.sys", "frame_rev1.mod", "frame_rev1_SIM.mod"]
    assert b"MODULE MOD_frame_rev1_SIM\n" in (out / "frame_rev1_SIM.mod").read_bytes()


def test_the_cli_passes_name_and_main(plan_as_drawn, tmp_path, capsys):
    (drawing,) = drawings(tmp_path, "frame_rev1")
    assert cli.main(["compile", drawing, "--robot", "irb140", "-o", str(tmp_path / "o"), "--name", "Cell3_Frame",
                     "--main"]) == 0
    text = (tmp_path / "o" / "Cell3_Frame.mod").read_text(encoding="latin-1")
    assert "MODULE MOD_Cell3_Frame\n" in text and "  PROC main()\n    Cell3_Frame;\n" in text
    assert cli.main(["compile", drawing, "--robot", "hp6", "-o", str(tmp_path / "j"), "--name", "frame"]) == 2
    assert "is not a NX100 job name" in capsys.readouterr().err
    assert not (tmp_path / "j").exists()


def test_a_plugin_that_takes_no_name_is_told_so(monkeypatch):
    import cad2robot
    from cad2robot import api

    class Bare:
        language = "rapid"

        @staticmethod
        def emit(planned, *, simulate=False):
            return {"x.txt": b"x"}

    monkeypatch.setattr(api, "choose_target", lambda robot, target=None, force=False: ("bare", Bare))
    planned = fx.make_program("irb140")
    assert cad2robot.emit(planned, "bare") == {"x.txt": b"x"}
    with pytest.raises(OptionError, match="target 'bare' takes no --name") as caught:
        cad2robot.emit(planned, "bare", name="frame")
    assert caught.value.exit_code == 2
