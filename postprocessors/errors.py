"""Errors of the back end: a planned program that a target language cannot express.

An emitter gathers every problem it finds before it fails, and raises them as one `EmitError`.
"""

from __future__ import annotations

from collections.abc import Sequence

from cad2robot.core.errors import Cad2RobotError

# Problems written out in the message of a collected error; `problems` keeps every one. One label
# value the controller cannot take fails every motion drawn on that layer: a line of thousands of
# copies would hide the first one, which is usually all the user needs to read.
MESSAGE_PROBLEMS = 20


class EmitError(Cad2RobotError):
    """The program cannot be written for this target (limits of the controller). Exit status 4.

    `problems` lists every problem found, each as one line ``<where>: <what> (<what to do>)``;
    an error raised for one problem lists just itself.
    """

    exit_code = 4

    def __init__(self, message: str, *, problems: Sequence[str] | None = None, **where) -> None:
        super().__init__(message, **where)
        self.problems = [str(self)] if problems is None else list(problems)

    @classmethod
    def collected(cls, errors: Sequence[EmitError]) -> EmitError:
        """One error for all of `errors`: the error itself when there is one, else one saying how
        many, the first in full, then the others on the same line (`problems` has them all)."""
        texts: list[str] = []
        for error in errors:
            texts += [text for text in error.problems if text not in texts]
        if len(errors) == 1 or len(texts) == 1:
            return errors[0]
        shown = "; ".join(f"({n}) {text}" for n, text in enumerate(texts[:MESSAGE_PROBLEMS], start=1))
        more = len(texts) - MESSAGE_PROBLEMS
        if more > 0:
            shown += f"; and {more} more"
        return cls(f"{len(texts)} problems: {shown}", problems=texts)


class ZoneError(EmitError):
    """A label's fly-by zone the path cannot hold: wider than the cap or than the moves around its point.

    Bad input (the WELD label), so exit status 2; every such zone is listed, like any `EmitError`.
    """

    exit_code = 2


class OptionError(EmitError):
    """An option this target cannot honour: a `--name` that breaks its name rules, `--main` where the
    language has no main routine. Bad input (exit status 2)."""

    exit_code = 2


class SettingError(EmitError):
    """A cell setting that this target cannot write a safe program without (a controller setting
    the program cannot state, such as INFORM's linear-speed unit). Bad input (exit status 2)."""

    exit_code = 2
