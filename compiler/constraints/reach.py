"""Reach: the chosen configuration exists at every sample (the torch pose is inside the workspace).

No threshold: a sample without a joint solution fails; the failure is said at the stretch's first sample.
The configuration search says it too, of the samples no configuration at all reaches (`unreached`).
"""

from __future__ import annotations

import numpy as np

from compiler.constraints import PATH, Constraint, Measured, Role, message, runs
from compiler.records import Failure

NO_CONFIGURATION_HINT = "move the work object closer to the robot, or change the torch angles or the tool"


class Reach(Constraint):
    name = "reach"
    order = 0
    stage = PATH
    roles = frozenset({Role.REACH})
    what = "torch pose"
    hint = "move the work object closer, or change the torch angles or the tool"

    def values(self, ctx) -> np.ndarray:
        return ctx.reachable.astype(float)

    def check(self, ctx, locate, groups=None, threshold=None):
        out = [self.failure(locate(a), None, None) for a, _ in runs(~ctx.reachable, groups)]
        return out, self.values(ctx)

    def unreached(self, reached_by_any: np.ndarray, locate, groups=None) -> list[Failure]:
        """One failure per stretch of samples that no configuration (no branch, no turn) reaches."""
        return [Failure.at(locate(a), self.name, None, None,
                           message(locate(a), NO_CONFIGURATION_HINT, Measured(self.what, None, None, "")))
                for a, _ in runs(~reached_by_any, groups)]


CONSTRAINT = Reach()
