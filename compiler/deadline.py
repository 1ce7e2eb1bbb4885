"""The overall time limit of one plan (`--max-plan-s`): a deadline the planner's long loops look at.

`plan()` opens it (`limit`); loops call `check(where)` at their heads (one clock read); past the
limit it raises a located `PlanningError` (exit 3). Outside a plan there is no limit.
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import time
from dataclasses import dataclass

from compiler.errors import PlanningError
from compiler.records import Failure

MAX_PLAN_S = 900.0  # default --max-plan-s: generous; the samples plan in seconds, big drawings in minutes


@dataclass(frozen=True)
class Deadline:
    """When the plan that opened it must stop (time.monotonic), and the limit it was given."""

    limit_s: float
    ends_at: float


# the plan running in this thread or task; a context variable, not a parameter of every loop: the
# loops that look at it are many and deep, and one process (batch) may run plans in several threads
_CURRENT: contextvars.ContextVar[Deadline | None] = contextvars.ContextVar("plan_deadline", default=None)


@contextlib.contextmanager
def limit(seconds: float | None):
    """The deadline of one plan, `seconds` from now (inf: none). None: the enclosing one's (a caller such
    as `cad2robot.compile_files` that opened it), else MAX_PLAN_S."""
    if seconds is None and _CURRENT.get() is not None:
        yield
        return
    seconds = MAX_PLAN_S if seconds is None else float(seconds)
    if not seconds > 0:
        raise ValueError(f"a plan's time limit must be > 0 s, not {seconds}")
    token = _CURRENT.set(Deadline(seconds, time.monotonic() + seconds))
    try:
        yield
    finally:
        _CURRENT.reset(token)


def remaining_s() -> float:
    """Seconds left of the current plan's limit (inf outside a plan)."""
    current = _CURRENT.get()
    return math.inf if current is None else max(0.0, current.ends_at - time.monotonic())


def check(where: str) -> None:
    """Raise PlanningError when the current plan is past its limit; `where` names the stage (and path)."""
    current = _CURRENT.get()
    if current is None or time.monotonic() <= current.ends_at:
        return
    text = (f"planning stopped at its time limit of {current.limit_s:g} s, in {where}; nothing was written "
            f"(give --max-plan-s more seconds for a drawing this big, or plan it in smaller drawings)")
    failure = Failure(None, None, "plan", None, None, None, "plan_time", current.limit_s, current.limit_s, text, unit="s")
    raise PlanningError(text, failures=[failure])
