"""The CLI dispatcher: every command listed, usage errors, and a reader that goes away."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
import sys

from cad2robot import cli

from conftest import REPO


def test_every_command_is_built_and_has_help():
    parser, modules = cli.build_parser()
    assert sorted(modules) == sorted(cli.COMMANDS)
    help_text = parser.format_help()
    for name in cli.COMMANDS:
        assert name in help_text


def test_no_command_prints_help_and_exits_2(capsys):
    assert cli.main([]) == cli.EXIT_BAD_INPUT
    assert "COMMAND" in capsys.readouterr().out


def _many_welds(path, n):
    """An ENTITIES-only DXF of n separate weld lines: its inspect JSON is far more than a pipe holds."""
    lines = ["0", "SECTION", "2", "ENTITIES"]
    for k in range(n):
        y = 10.0 * k
        lines += ["0", "LINE", "8", "WELD 0 150 21 10 0", "10", "0", "20", str(y), "30", "0",
                  "11", "100", "21", str(y), "31", "0"]
    lines += ["0", "ENDSEC", "0", "EOF"]
    path.write_text("\n".join(lines) + "\n", encoding="ascii")
    return path


def test_a_closed_pipe_is_not_an_error(tmp_path):
    # `cad2robot inspect FILE --json | head -c 100`: the reader leaves after a few bytes
    drawing = _many_welds(tmp_path / "many.dxf", 600)
    proc = subprocess.Popen([sys.executable, "-m", "cad2robot.cli", "inspect", str(drawing), "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=REPO)
    head = proc.stdout.read(100)
    proc.stdout.close()
    err = proc.stderr.read()
    proc.wait(timeout=60)
    assert head.startswith(b"{")
    assert proc.returncode == 0, err
    # only the drawing's one warning (it has no header: unitless), nothing about the pipe
    assert err.decode().splitlines() == [f"cad2robot inspect: warning: {drawing}: no $INSUNITS in the header: the "
                                         "drawing is unitless, read as millimetres"]


def test_version_is_the_distributions(capsys):
    from importlib import metadata

    from cad2robot.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"cad2robot {metadata.version('cad2robot')}"


def test_compile_prints_the_times_check_prints(tmp_path, capsys):
    from cad2robot.cli import main

    sample = Path(__file__).parent.parent / "samples" / "book_linear_weld.dxf"
    assert main(["check", str(sample), "--robot", "irb1400"]) == 0
    checked = [line for line in capsys.readouterr().out.splitlines() if line.startswith("cycle ")][0]
    assert main(["compile", str(sample), "--robot", "irb1400", "-o", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert checked.split(";")[0] in out  # "cycle 22.74 s, weld 20.20 s, air 2.54 s"


@pytest.mark.parametrize("command", ["inspect", "check", "compile", "preview"])
def test_every_command_that_reads_a_drawing_takes_the_reader_options(command, capsys):
    from cad2robot.cli import build_parser

    parser, _ = build_parser()
    args = parser.parse_args([command, "x.dxf", "--join-tol-mm", "0.2", "--chord-tol-mm", "0.05"]
                             + ([] if command == "inspect" else ["--robot", "irb1400"]))
    assert (args.join_tol_mm, args.chord_tol_mm) == (0.2, 0.05)
    sub = parser._subparsers._group_actions[0].choices[command]
    assert "FILE" in sub.format_usage() and ".glb" in sub.format_help()
