"""Torch frame: along a weld the torch direction must be defined (the seam not along its reference).

Where the seam runs within ~6 deg of the reference direction (no faces drawn next to it) the work angle has no meaning.
"""

from __future__ import annotations

import numpy as np

from compiler.constraints import FRAMES, Constraint, runs

MIN_TORCH_SINE = 0.1  # seam within ~6 deg of the torch reference: no defined torch frame


class TorchFrame(Constraint):
    name = "torch_frame"
    order = 5
    stage = FRAMES
    what = "torch direction"
    hint = ("the seam runs along the torch reference direction: draw the workpiece faces next to it (3DFACE) "
            "so the torch direction is defined")
    fixed_threshold = MIN_TORCH_SINE

    def values(self, ctx) -> np.ndarray:
        return ctx.torch_sine

    def check(self, ctx, locate, groups=None, threshold=None):
        bad = self.values(ctx) < (self.threshold(ctx.settings) if threshold is None else threshold)
        return [self.failure(locate(a), None, None) for a, _ in runs(bad)], self.values(ctx)


CONSTRAINT = TorchFrame()
