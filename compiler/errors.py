"""Errors of the middle end: cell files (bad input) and plans that fail a check."""

from __future__ import annotations

from cad2robot.core.errors import Cad2RobotError


class CellError(Cad2RobotError):
    """The cell file or a robot/cell option is wrong. Exit status 2."""

    exit_code = 2


class PlanningError(Cad2RobotError):
    """A plan failed one or more checks; `failures` lists every one. Exit status 3.

    Each failure is a `compiler.records.Failure` (path, segment, kind, layer, line, distance_mm,
    check, value, threshold, message); `report` is the `PlanReport` of what was planned, when known;
    `partial` the `PlannedProgram` of what was planned up to where it stopped (report, trajectory, the
    drawing; for report.json, traj.csv and the preview, never for a program), when known.
    """

    exit_code = 3

    def __init__(self, message: str, *, failures=None, report=None, partial=None, **where) -> None:
        self.failures = list(failures or [])
        self.report = report
        self.partial = partial
        super().__init__(message, **where)
