"""Configuration: one robot configuration (one IK branch, axes 4 and 6 unwrapped) covers the whole path.

Said by the configuration search when every sample is reachable but no branch reaches them all without
a flip (compiler/search/configurations.py); no threshold and no values per sample.
"""

from __future__ import annotations

import numpy as np

from compiler.constraints import SEARCH, Constraint, Role, message
from compiler.records import Failure, Location

FLIP_HINT = ("the robot would have to change configuration here (not possible inside a linear move): "
             "split the path, allow the torch to turn, or move the work object")
NONE_HINT = ("no single robot configuration covers the whole path without a flip: "
             "split the path, allow the torch to turn, or move the work object")


class Configuration(Constraint):
    """Said by the search, not checked per sample: `check_path` runs the PATH stage only."""

    name, order, stage = "configuration", 1, SEARCH
    roles = frozenset({Role.CONFIGURATION})
    what, hint = "robot configuration", NONE_HINT

    def values(self, ctx) -> np.ndarray:
        raise TypeError("the configuration check has no values per sample: the search says where it fails")

    def change_needed(self, location: Location) -> Failure:
        """The branch that covers most of the path gives out here, and no named singularity says why."""
        return self._failure(location, "configuration change needed", FLIP_HINT)

    def none_found(self, location: Location) -> Failure:
        """No branch covers the path, and no other check says where it fails."""
        return self._failure(location, "no configuration", NONE_HINT)

    def _failure(self, location: Location, text: str, hint: str) -> Failure:
        return Failure.at(location, self.name, None, None, message(location, hint, text=text))


CONSTRAINT = Configuration()
