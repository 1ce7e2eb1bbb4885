"""Fuzz: mutated real samples through `inspect`, `check` and `compile` give success or one of the
project's own errors (a Cad2RobotError subclass, one line, exit 2, 3 or 4), never another exception.

Seeded and deterministic: the same mutations every run. Mutations as files get damaged: bytes
flipped, the file cut short, lines deleted or duplicated, numbers perturbed (scaled, shifted,
made huge, tiny, negative, non-finite or not numbers). `CAD2ROBOT_FUZZ_CASES` sets how many cases
per sample (default 8: about half a minute of the suite); a larger number is a longer hunt.
"""

from __future__ import annotations

import logging
import os
import random
import re

import pytest

from cad2robot.cli import main

CASES = int(os.environ.get("CAD2ROBOT_FUZZ_CASES", "8"))
SAMPLES = ("book_linear_weld", "box_frame_fillets", "insert_weld_groups", "spline_seam", "tilted_arc_seam")
ROBOTS = ("irb1400", "irb140", "hp6", "irb1500")
_NUMBER = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$")
_STRANGE = ("1e300", "-1e300", "1e-300", "0", "-0.0", "nan", "inf", "1e20", "12,5", "--1", "0x10", "")


def mutate(data: bytes, rng: random.Random) -> tuple[bytes, str]:
    """One to three mutations of the DXF bytes, and what they were (for the failure message)."""
    lines = data.split(b"\n")
    done = []
    for _ in range(rng.randint(1, 3)):
        kind = rng.choice(["flip", "truncate", "delete", "duplicate", "number", "number", "number"])
        if kind == "flip":
            blob = bytearray(b"\n".join(lines))
            at = rng.randrange(len(blob))
            blob[at] ^= 1 << rng.randrange(8)
            lines = bytes(blob).split(b"\n")
            done.append(f"flip byte {at}")
        elif kind == "truncate":
            blob = b"\n".join(lines)
            at = rng.randrange(len(blob))
            lines = blob[:at].split(b"\n")
            done.append(f"truncate at {at}")
        elif kind in ("delete", "duplicate") and len(lines) > 2:
            at = rng.randrange(len(lines) - 1)
            count = rng.choice([1, 1, 2])
            chunk = lines[at:at + count]
            lines[at:at + count] = [] if kind == "delete" else chunk + chunk
            done.append(f"{kind} {count} line(s) at {at + 1}")
        elif kind == "number":
            numeric = [k for k, line in enumerate(lines) if k % 2 == 1 and _NUMBER.match(line.decode("latin-1"))]
            if not numeric:
                continue
            k = rng.choice(numeric)
            value = float(lines[k])
            how = rng.choice(["scale", "shift", "strange", "round"])
            if how == "scale":
                new = repr(value * rng.choice([-1.0, 1e-6, 1.0000001, 0.999, 1e3, 1e9]))
            elif how == "shift":
                new = repr(value + rng.choice([1e-9, 1e-4, -0.005, 0.02, 1.0]))
            elif how == "round":
                new = f"{value:.4f}"
            else:
                new = rng.choice(_STRANGE)
            lines[k] = new.encode()
            done.append(f"line {k + 1}: {value!r} -> {new!r}")
    return b"\n".join(lines), "; ".join(done) or "none"


def _cases():
    for name in SAMPLES:
        for k in range(CASES):
            yield pytest.param(name, k, id=f"{name}-{k}")


def run_cli(argv, capsys) -> tuple[int, str]:
    """The CLI in-process: its exit status and stderr. An exception other than the project's own
    (which main() turns into a status) propagates and fails the test with its traceback."""
    status = main(argv)
    return status, capsys.readouterr().err


@pytest.mark.parametrize("sample, k", list(_cases()))
def test_a_mutated_sample_gives_a_result_or_a_project_error(sample, k, samples_dir, tmp_path, capsys):
    rng = random.Random(f"{sample}/{k}")
    data, what = mutate((samples_dir / f"{sample}.dxf").read_bytes(), rng)
    path = tmp_path / f"{sample}.dxf"
    path.write_bytes(data)
    logging.disable(logging.WARNING)  # TOPP-RA's own log lines
    try:
        status, err = run_cli(["inspect", str(path)], capsys)
        assert status in (0, 2), (what, err)
        if status != 0:
            _one_line_error("inspect", err, what)
            return
        robot = ROBOTS[k % len(ROBOTS)]
        # the plan is the slow part: each readable case goes through one of check and compile
        if k % 2 == 0:
            status, err = run_cli(["check", str(path), "--robot", robot, "--report", str(tmp_path / "r.json")], capsys)
            command = "check"
        else:
            status, err = run_cli(["compile", str(path), "--robot", robot, "-o", str(tmp_path / "out")], capsys)
            command = "compile"
    finally:
        logging.disable(logging.NOTSET)
    assert status in (0, 2, 3, 4), (what, err)
    if status != 0:
        _one_line_error(command, err, what)
        if command == "compile":
            assert not (tmp_path / "out").exists(), what  # fail closed: nothing written


def _one_line_error(command: str, err: str, what: str) -> None:
    errors = [line for line in err.splitlines() if line.startswith(f"cad2robot {command}: error: ")]
    others = [line for line in err.splitlines()
              if not line.startswith((f"cad2robot {command}: warning: ", f"cad2robot {command}: ... and",
                                      f"cad2robot {command}: error: ", f"cad2robot {command}: "))]
    assert len(errors) == 1 or (command == "check" and "check(s) failed" in err), (what, err)
    assert others == [], (what, err)
    assert "Traceback" not in err, (what, err)


def test_every_short_file_reads_or_is_a_project_error(samples_dir, tmp_path):
    # the files under 64 bytes go to the text path: `0/EOF` alone once raised IndexError in the
    # numpy scan, whose word gathers index an empty view (issue 12)
    import importers
    from cad2robot.core.errors import Cad2RobotError

    data = (samples_dir / "book_linear_weld.dxf").read_bytes()
    rng = random.Random(12)
    alphabet = b"0123456789\n\r -.EOFSECTIONLINE"
    cases = [data[:n] for n in range(0, 200)] + [data[-n:] for n in range(1, 120)]
    cases += [b"0\nEOF\n", b" 0\nEOF\n", b"0\r\nEOF\r\n", b"0\nEOF", b"999\nEOF\n0\nEOF\n"]
    cases += [bytes(rng.choice(alphabet) for _ in range(rng.randint(0, 100))) for _ in range(400)]
    path = tmp_path / "short.dxf"
    for case in cases:
        path.write_bytes(case)
        try:
            importers.load(path)
        except Cad2RobotError as error:
            assert error.file == str(path) and "\n" not in str(error), case
