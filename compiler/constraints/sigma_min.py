"""Manipulability: the smallest singular value of the (length-scaled) Jacobian stays above a floor.

Catches any singularity, including ones the three named margins miss; compiler/robot/margins.py scales the Jacobian.
"""

from __future__ import annotations

from compiler.constraints import MarginConstraint
from compiler.cell.settings import Field, Threshold


class SigmaMin(MarginConstraint):
    name = "sigma_min"
    order = 40
    margin_key = "sigma_min"
    what = "smallest singular value of the Jacobian"
    hint = "move the work object away from singular poses"
    unit = ""
    setting = Threshold("sigma_min", Field("number", 0.0, 10.0), 0.02)
    report_key = "min_sigma"
    report_digits = 5
    table = ("sigma", ".3f", 1.0)


CONSTRAINT = SigmaMin()
