"""The error base of the whole tool chain: one base type here, one subclass per stage.

The CLI catches `Cad2RobotError` once and prints `str(error)` as a single line.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


def place(file: str | None, line: int | None, layer: str | None) -> str:
    """'file:line, layer 'L'' from what is known of a place ('' when nothing is)."""
    parts = []
    if file:
        parts.append(file + (f":{line}" if line is not None else ""))
    elif line is not None:
        parts.append(f"line {line}")
    if layer is not None:
        parts.append(f"layer {layer!r}")
    return ", ".join(parts)


class Cad2RobotError(Exception):
    """Base of every error a user can act on.

    `str()` is one line: ``<where>: <what> (<what to do>)``. `where` is built from the
    file, line and layer that are known; `hint` says what to do.
    """

    exit_code = 2

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        layer: str | None = None,
        hint: str | None = None,
    ) -> None:
        self.message = message
        self.file = file
        self.line = line
        self.layer = layer
        self.hint = hint
        super().__init__(str(self))

    def where(self) -> str:
        return place(self.file, self.line, self.layer)

    def __str__(self) -> str:
        where = self.where()
        text = f"{where}: {self.message}" if where else self.message
        if self.hint:
            text += f" ({self.hint})"
        # one line, whatever the message carries
        return " ".join(text.split())


class WarningCode(enum.Enum):
    """What kind of thing a warning is, for code that acts on it (tests, `weld`'s own unit warning).

    The value is what report.json and `inspect --json` write as the warning's "code".
    """

    UNITLESS = "unitless"  # the drawing says no length unit (or one not known): read as millimetres
    UNITS_OVERRIDDEN = "units-overridden"  # `--units` replaced the unit the drawing says


@dataclass(frozen=True)
class WarningRecord:
    """Something a stage noticed and went on with (a unitless drawing read as mm, a block left out).

    `source` names the stage that said it ("dxf", "mesh", "paths", ...); `file`, `line` and
    `layer` are its place as far as known, `text` what it is, `code` its kind where code acts on it
    (`WarningCode`, else None). Every command prints `str()` (one line, place first) to stderr;
    report.json carries `to_dict()` (`from_dict` reads it back); `--strict` makes the first one an
    error (`as_error`).
    """

    text: str
    file: str | None = None
    line: int | None = None
    layer: str | None = None
    source: str = "reader"
    code: WarningCode | None = None

    def where(self) -> str:
        return place(self.file, self.line, self.layer)

    def __str__(self) -> str:
        where = self.where()
        return " ".join((f"{where}: {self.text}" if where else self.text).split())

    def to_dict(self) -> dict:
        return {"source": self.source, "file": self.file, "line": self.line, "layer": self.layer, "text": self.text,
                "code": None if self.code is None else self.code.value, "message": str(self)}

    @classmethod
    def from_dict(cls, data: dict) -> WarningRecord:
        """The record `to_dict` wrote (report.json's "warnings"); an unknown code is read as None."""
        code = {c.value: c for c in WarningCode}.get(data.get("code"))
        return cls(data["text"], data.get("file"), data.get("line"), data.get("layer"), data.get("source", "reader"),
                   code)

    def as_error(self, error_type=None) -> Cad2RobotError:
        """The warning as an error of `error_type` (exit 2) with its place, for `--strict`."""
        return (error_type or Cad2RobotError)(f"warning treated as an error (--strict): {self.text}", file=self.file,
                                              line=self.line, layer=self.layer,
                                              hint="fix the drawing, or run without --strict")
