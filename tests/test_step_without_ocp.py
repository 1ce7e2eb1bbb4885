"""Without the `step` extra a STEP file is refused with the install line (exit 2), not a traceback.

Runs with or without OCP installed: `import OCP` is made to fail, and the reader must refuse
before it reads a byte of the file.
"""

from __future__ import annotations

import sys

import pytest

import cad2robot
from cad2robot.cli import main
from importers.errors import InputError


@pytest.mark.parametrize("suffix", [".step", ".stp", ".STEP"])
def test_without_ocp_a_step_file_is_refused_with_the_install_line(tmp_path, monkeypatch, capsys, suffix):
    import importers.step as step

    file = tmp_path / f"part{suffix}"
    file.write_text("ISO-10303-21;\nEND-ISO-10303-21;\n")
    monkeypatch.setattr(step, "_OCP", None)
    monkeypatch.setitem(sys.modules, "OCP", None)  # `import OCP` raises ImportError
    with pytest.raises(InputError, match="needs Open CASCADE") as error:
        cad2robot.load(file)
    assert error.value.hint == "pip install 'cad2robot[step]'" and error.value.file == str(file)
    assert main(["inspect", str(file)]) == 2
    err = capsys.readouterr().err
    assert "pip install 'cad2robot[step]'" in err and str(file) in err and "Traceback" not in err
