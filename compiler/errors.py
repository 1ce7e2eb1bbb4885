"""Errors of the middle end: cell files (bad input) and plans that fail a check."""

from __future__ import annotations

from cad2robot.core.errors import Cad2RobotError


class CellError(Cad2RobotError):
    """The cell file or a robot/cell option is wrong. Exit status 2."""

    exit_code = 2


class PlanningError(Cad2RobotError):
    """A plan failed one or more checks; `failures` lists every one. Exit status 3.

    Each failure is a `compiler.records.Failure` (path, segment, kind, layer, line, distance_mm,
    check, value, threshold, message); `failed` is the `compiler.program.FailedPlan` of what was
    planned up to where it stopped (its report, trajectory and drawing; for report.json, traj.csv and
    the preview, never for a program), when the planner got that far; `report` its `PlanReport`
    (or the report given alone). `partial` is `failed` by the name the preview and `check` read.
    """

    exit_code = 3

    def __init__(self, message: str, *, failures=None, report=None, failed=None, **where) -> None:
        self.failed = failed
        self.failures = list(failures if failures is not None else failed.failures if failed is not None else [])
        self.report = report if report is not None or failed is None else failed.report
        super().__init__(message, **where)

    @property
    def partial(self):
        """The failed plan (`failed`): what was planned up to where it stopped, or None."""
        return self.failed
