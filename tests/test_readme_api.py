"""The README's "Python API" section is true: its code block runs as written and every name it uses exists.

The oracle is the README's own text: the outputs its comments promise, and the weld line of the
sample read by hand from the DXF (its length over the label's speed bounds the cycle time from below).
"""

from __future__ import annotations

import ast
import builtins
import contextlib
import importlib
import io
import re
import shutil

import pytest

import cad2robot
from support import REPO

README = (REPO / "README.md").read_text(encoding="utf-8")


def api_section() -> str:
    start = README.index("## Python API")
    return README[start:README.index("\n## ", start + 1)]


def api_code() -> str:
    (block,) = re.findall(r"```python\n(.*?)```", api_section(), flags=re.S)
    return block


def promised(code: str, marker: str) -> object:
    """The value a comment in the block promises, on the line that holds `marker`."""
    (line,) = [line for line in code.splitlines() if marker in line]
    return ast.literal_eval(line.split("#", 1)[1].strip())


def book_weld() -> tuple[float, float]:
    """(length m, speed m/s) of the sample's one weld LINE, read from the DXF by hand: the group
    codes 10/20/30 and 11/21/31 of the LINE on the WELD layer, the speed from its label."""
    pairs = (REPO / "samples" / "book_linear_weld.dxf").read_text().splitlines()
    codes = [(pairs[i].strip(), pairs[i + 1].strip()) for i in range(0, len(pairs) - 1, 2)]
    lines = []
    for k, (code, value) in enumerate(codes):
        if code == "0" and value == "LINE":
            fields = {}
            for c, v in codes[k + 1:]:
                if c == "0":
                    break
                fields.setdefault(c, v)
            if fields["8"].split()[:2] == ["WELD", "0"]:  # type 0: arc on
                lines.append(fields)
    (weld,) = lines
    start = [float(weld[c]) for c in ("10", "20", "30")]
    end = [float(weld[c]) for c in ("11", "21", "31")]
    length_mm = sum((a - b) ** 2 for a, b in zip(start, end)) ** 0.5
    speed_mm_s = float(weld["8"].split()[-2])  # WELD <type> <A> <V> [<wire>] <speed mm/s> <zone mm>
    return length_mm / 1000, speed_mm_s / 1000


def test_the_api_block_runs_and_prints_what_its_comments_say(tmp_path, monkeypatch):
    code = api_code()
    shutil.copytree(REPO / "samples", tmp_path / "samples")
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {"__name__": "readme"})
    first, second = out.getvalue().splitlines()

    cycle_text, names_text = first.split(" ", 1)
    assert ast.literal_eval(names_text) == sorted(promised(code, "cad2robot.emit("))
    length_m, speed_m_s = book_weld()
    assert float(cycle_text) > length_m / speed_m_s  # the weld alone takes that long, and there is air time too

    written = ast.literal_eval(second)
    assert written == promised(code, "result.written")
    for name in written:
        program = (tmp_path / name).read_text(encoding="latin-1")
        assert "MODULE " in program and "ENDMODULE" in program


def test_every_name_the_api_section_uses_exists():
    section = api_section()
    # `cad2robot.api.reader_options_of`: a submodule's name, resolved through the module
    paths = set(re.findall(r"\bcad2robot((?:\.[A-Za-z_]\w*)+)", section))
    for path in sorted(p for p in paths if p.count(".") > 1):
        module, _, attribute = f"cad2robot{path}".rpartition(".")
        assert hasattr(importlib.import_module(module), attribute), f"README names cad2robot{path}, which does not exist"
    dotted = {p[1:] for p in paths if p.count(".") == 1}
    called = set(re.findall(r"`([A-Za-z_]\w*)\(", section)) - set(dir(builtins))
    errors = set(re.findall(r"`([A-Z]\w*Error)`", section))
    assert {"load", "load_cell", "plan", "emit", "compile", "compile_files", "Cad2RobotError"} <= dotted | called | errors
    assert {"InputError", "CellError", "PlanningError", "EmitError"} <= errors
    for name in sorted(dotted | called | errors):
        assert hasattr(cad2robot, name), f"README names cad2robot.{name}, which does not exist"
        assert name in dir(cad2robot)
    for name in errors:
        assert issubclass(getattr(cad2robot, name), cad2robot.Cad2RobotError)


@pytest.mark.parametrize("name", ["InputError", "CellError", "PlanningError", "EmitError"])
def test_each_stage_error_is_the_one_its_stage_raises(name):
    """`except cad2robot.X` catches what the stage raises: the same class, not a copy."""
    import compiler.errors
    import importers.errors
    import postprocessors.errors

    home = {"InputError": importers.errors, "CellError": compiler.errors, "PlanningError": compiler.errors,
            "EmitError": postprocessors.errors}[name]
    assert getattr(cad2robot, name) is getattr(home, name)


def test_the_readme_except_clause_catches_a_failing_plan():
    program = cad2robot.load(REPO / "samples" / "book_linear_weld.dxf")
    cell = cad2robot.load_cell("irb1400", wobj={"origin_mm": [5000.0, -350.0, 200.0]})  # 5 m away: out of reach
    with pytest.raises(cad2robot.PlanningError) as caught:
        cad2robot.plan(program, cell)
    assert caught.value.failures and caught.value.report is not None


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'plan_everything'"):
        cad2robot.plan_everything  # noqa: B018
