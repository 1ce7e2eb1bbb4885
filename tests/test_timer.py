"""The planner's stage timer: seconds by stage, a stage measured inside another counted only once.

A hand-advanced clock is the oracle (no wall time is measured here), and a real plan's timings have
every stage that bench_plan reads.
"""

from __future__ import annotations

import pytest

from compiler.timer import STAGES, StageTimer


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_inner_stages_are_taken_out_of_the_outer_one():
    clock = Clock()
    timer = StageTimer(clock)
    with timer.measure("motions"):
        clock.now += 1.0
        with timer.measure("toppra"):
            clock.now += 2.0
        clock.now += 0.5
        with timer.measure("toppra"):
            clock.now += 0.25
    with timer.measure("report"):
        clock.now += 4.0
    got = timer.timings()
    assert got.of("motions") == 1.5 and got.of("toppra") == 2.25 and got.of("report") == 4.0
    assert got.total_s == 7.75 and sum(got.seconds.values()) == 7.75
    assert set(got.seconds) == set(STAGES)
    with pytest.raises(TypeError):
        got.seconds["report"] = 0.0  # a finished plan's timings are read, not written


def test_a_stage_that_raises_is_still_counted_and_unknown_stages_are_refused():
    clock = Clock()
    timer = StageTimer(clock)
    with pytest.raises(ValueError), timer.measure("checks"):
        clock.now += 3.0
        raise ValueError("a check failed")
    assert timer.timings().of("checks") == 3.0
    with pytest.raises(KeyError, match="no such planner stage"):
        with timer.measure("ik_s"):
            pass


def test_a_plan_carries_its_timings():
    import cad2robot
    from support import SAMPLES

    program = cad2robot.load(SAMPLES / "book_linear_weld.dxf")
    planned = cad2robot.plan(program, cad2robot.load_cell("irb1400"))
    timings = planned.timings
    assert timings.samples > 0
    assert all(timings.of(stage) >= 0.0 for stage in STAGES)
    assert sum(timings.seconds.values()) <= timings.total_s + 1e-9
    assert timings.of("ik") > 0.0 and timings.of("toppra") > 0.0 and timings.of("checks") > 0.0
