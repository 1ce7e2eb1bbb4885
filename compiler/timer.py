"""Where a plan's time goes: seconds by stage, measured by one small timer the planner hands down.

Not part of the report (wall time is not reproducible); benchmarks/bench_plan.py reads it.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import dataclass
from types import MappingProxyType
from typing import Mapping

# ik, margins and toppra wherever they run; the other stages without them (a stage measured inside
# another is taken out of the outer one's seconds)
STAGES = ("ik", "margins", "toppra", "paths", "search", "checks", "transits", "motions", "trajectory", "report")


@dataclass(frozen=True)
class PlanTimings:
    """A finished plan's seconds by stage (`STAGES`), its total and the path samples it planned."""

    seconds: Mapping[str, float]
    total_s: float
    samples: int

    def of(self, stage: str) -> float:
        return self.seconds[stage]


class StageTimer:
    """Seconds by stage of one plan: `with timer.measure("search"): ...`; nested stages are not
    counted twice (toppra inside the motions counts as toppra only)."""

    def __init__(self, clock=time.perf_counter) -> None:
        self._clock = clock
        self._seconds = dict.fromkeys(STAGES, 0.0)
        self._inner: list[float] = []  # per open stage: seconds of the stages measured inside it
        self._start = clock()
        self.samples = 0

    @contextmanager
    def measure(self, stage: str):
        if stage not in self._seconds:
            raise KeyError(f"no such planner stage: {stage} (one of {', '.join(STAGES)})")
        t0 = self._clock()
        self._inner.append(0.0)
        try:
            yield
        finally:
            elapsed = self._clock() - t0
            self._seconds[stage] += elapsed - self._inner.pop()
            if self._inner:
                self._inner[-1] += elapsed

    def count_samples(self, count: int) -> None:
        self.samples = count

    def timings(self) -> PlanTimings:
        """The seconds so far, as a frozen record (the total from the timer's making)."""
        return PlanTimings(MappingProxyType(dict(self._seconds)), self._clock() - self._start, self.samples)
