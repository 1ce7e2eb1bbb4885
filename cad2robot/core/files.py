"""Writing output files: all of them or none, with the mode the user's umask asks for.

Every command and the Python API write through here; nothing else creates output files.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable, Mapping, Union

from cad2robot.core.errors import Cad2RobotError

# an output is its bytes, or a function that writes it to the (temporary) path it is given
Output = Union[bytes, Callable[[str], object]]


class OutputError(Cad2RobotError):
    """An output file cannot be written (folder missing and not creatable, no permission). Exit 2."""

    exit_code = 2


def file_mode() -> int:
    """Mode of a newly created file under the process umask (mkstemp alone makes files private)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def check_folder(folder, flag: str | None = None) -> None:
    """OutputError when `folder` (made if missing) cannot be a folder: it, or a folder above it, is a file.
    `flag` names the option that gave it (`-o`), for the message."""
    folder = Path(folder) if str(folder) else Path(".")
    for above in (folder, *folder.parents):
        if above.exists():
            if not above.is_dir():
                named = "" if above == folder else f" (in the path of {folder})"
                given = f"{flag} names the folder the programs go into" if flag else "the output goes into a folder"
                raise OutputError(f"{above} is a file, not a folder{named}",
                                  hint=f"{given}: give a folder, which is made if missing, or move the file away")
            return


def _check_outputs(outputs) -> None:
    """Each output path names a file in a folder: plain messages before anything is written."""
    for path in outputs:
        path = Path(path)
        if path.is_dir():
            raise OutputError(f"{path} is a folder, not a file", hint="give the path of a file to write")
        check_folder(path.parent)


def write_atomically(outputs: Mapping[Path, Output]) -> list[Path]:
    """Write every output to a temporary file beside it, then rename them all into place.

    If any output fails (an OSError, or the writer function's own error), every temporary file is
    removed and nothing of this call is left on disk. Returns the paths written, in order.
    """
    _check_outputs(outputs)
    temps: list[tuple[Path, Path]] = []
    try:
        for path, data in outputs.items():
            path = Path(path)
            directory = path.parent if str(path.parent) else Path(".")
            directory.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=directory)
            temps.append((Path(tmp), path))
            if callable(data):
                os.close(fd)
                data(tmp)
            else:
                with os.fdopen(fd, "wb") as handle:
                    handle.write(bytes(data))
            os.chmod(tmp, file_mode())
        for tmp, path in temps:
            os.replace(tmp, path)
    except OSError as error:
        raise OutputError(f"cannot write {getattr(error, 'filename', None) or 'the output'}: "
                          f"{error.strerror or error}", hint="choose a writable output path") from None
    finally:
        for tmp, _ in temps:
            if tmp.exists():
                tmp.unlink()
    return [path for _, path in temps]


def write_text(path, text: str) -> Path:
    """One UTF-8 text file with LF line ends, written atomically."""
    return write_atomically({Path(path): text.encode("utf-8")})[0]
