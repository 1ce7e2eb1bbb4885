"""The error base of the whole tool chain: one base type here, one subclass per stage.

The CLI catches `Cad2RobotError` once and prints `str(error)` as a single line.
"""

from __future__ import annotations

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


@dataclass(frozen=True)
class WarningRecord:
    """Something a stage noticed and went on with (a unitless drawing read as mm, a block left out).

    `source` names the stage that said it ("dxf", "mesh", "paths", ...); `file`, `line` and
    `layer` are its place as far as known, `text` what it is. Every command prints `str()` (one
    line, place first) to stderr; report.json carries `to_dict()`; `--strict` makes the first one
    an error (`as_error`).
    """

    text: str
    file: str | None = None
    line: int | None = None
    layer: str | None = None
    source: str = "reader"

    def where(self) -> str:
        return place(self.file, self.line, self.layer)

    def __str__(self) -> str:
        where = self.where()
        return " ".join((f"{where}: {self.text}" if where else self.text).split())

    def __contains__(self, part: str) -> bool:
        """Text search, as on the plain strings warnings used to be: `"unitless" in warning`."""
        return part in str(self)

    def to_dict(self) -> dict:
        return {"source": self.source, "file": self.file, "line": self.line, "layer": self.layer, "text": self.text,
                "message": str(self)}

    def as_error(self, error_type=None) -> Cad2RobotError:
        """The warning as an error of `error_type` (exit 2) with its place, for `--strict`."""
        return (error_type or Cad2RobotError)(f"warning treated as an error (--strict): {self.text}", file=self.file,
                                              line=self.line, layer=self.layer,
                                              hint="fix the drawing, or run without --strict")
