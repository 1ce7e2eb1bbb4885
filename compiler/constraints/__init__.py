"""The constraint table: every per-sample check of a plan, one object per file of this package.

A constraint says what it needs (its stage), its threshold and cell key, its values per sample, its
failure text and its report column; the planner, the report, `check`'s table and the preview's
markers all read this one table (docs/architecture.md shows how to add one).
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field

import numpy as np

from compiler.records import AxisReading, Failure, Location
from compiler.settings import PlanSettings, Threshold

# stages: what a constraint's values are computed from
FRAMES = "frames"  # the torch frames of a path, before any joint solution (per path sample)
PATH = "path"  # a path's joint solution (per path sample)
TRAJECTORY = "trajectory"  # the timed trajectory (per time step)


@dataclass(eq=False)
class PathContext:
    """What the path-stage constraints read: one path's joint solution and its samples.

    `margins` is the margin table of `compiler.margins` (reduced per sample), made once and shared
    by the margin constraints; `reachable` marks samples where the branch exists (q not NaN).
    """

    robot: object
    settings: PlanSettings
    q: np.ndarray  # (N, 6), NaN where the branch does not reach
    s: np.ndarray  # (N,) path parameter
    speed: np.ndarray  # (N,) TCP speed the sample is driven at
    weld_mask: np.ndarray  # (N,) arc on
    margins: dict | None = None
    scene: object | None = None  # compiler.bodies.CollisionScene (None: collision not checked)
    near_seam: np.ndarray | None = None  # (N,) where the torch's exempt tip may touch the work
    # the samples run in order along one motion: clearances well above the threshold may be bounds
    sequence: bool = True
    reachable: np.ndarray = field(init=False)
    cache: dict = field(init=False, default_factory=dict)  # values several constraints share

    def __post_init__(self) -> None:
        self.reachable = ~np.isnan(self.q).any(axis=1)
        if self.margins is None and self.reachable.any():
            self.margins = margin_table(self.robot, np.where(self.reachable[:, None], self.q, 0.0))

    @property
    def q_or_zero(self) -> np.ndarray:
        return np.where(self.reachable[:, None], self.q, 0.0)

    def clearances(self):
        """The collision scene's clearances at every sample (computed once, shared)."""
        if "clearances" not in self.cache:
            from compiler.bodies import clearances

            near = self.weld_mask if self.near_seam is None else self.near_seam
            # the samples of one path in order: the sequence query may skip what is provably clear
            self.cache["clearances"] = clearances(self.scene, self.q_or_zero, near,
                                                  sequence=sequence_threshold(self.settings) if self.sequence else None)
        return self.cache["clearances"]


@dataclass(eq=False)
class FramesContext:
    """What the frames-stage constraints read: the torch frames of the welds of one path."""

    settings: PlanSettings
    torch_sine: np.ndarray  # (N,) sine between the seam tangent and the torch reference direction


@dataclass(eq=False)
class TrajectoryContext:
    """What the trajectory-stage constraints read: the sampled joint trajectory."""

    robot: object
    settings: PlanSettings
    qd: np.ndarray  # (T, 6) rad/s
    qdd: np.ndarray  # (T, 6) rad/s^2


class Constraint:
    """One check on every sample. Subclasses set the attributes and `values` (and may override more).

    `sense` "min": a value below the threshold fails (margins); "max": above it fails (ratios).
    Thresholds and values are in `unit` (deg, mm, "" or "ratio"): SI x `per_si`.
    """

    name = ""  # check name in failures and the key of its threshold in PlanSettings.thresholds
    order = 100  # place in the table: failures, report columns and `check`'s table follow it
    stage = PATH
    what = ""  # in the failure text: "<what> is 3.2 deg, below the threshold 5 deg"
    hint = ""  # what to do, in the failure text
    unit = ""
    sense = "min"
    per_si = 1.0  # SI threshold -> unit (1 / DEG for degrees)
    setting: Threshold | None = None  # its [thresholds] key in the cell file; None: a fixed threshold
    fixed_threshold: float | None = None  # the threshold (in `unit`) when it has no cell key
    report_key: str | None = None  # column in report.json segments (min or max over the segment)
    report_digits = 3
    table: tuple[str, str, float] | None = None  # (header, format, scale) of its column in `check`'s table
    marker = False  # the preview marks samples within 150 % of the threshold
    marker_on_joint_moves = False  # ... also on joint moves (else only on Cartesian motions)
    scored = False  # the configuration search maximises value / threshold (margins)
    tolerance = 0.0  # a "max" value fails above threshold + tolerance
    detail_key: str | None = None  # report column naming what the worst sample is about (e.g. the closest pair)
    reading: tuple[str, str] | None = None  # (quantity, unit) of the axis a failure names (`readings`)

    def threshold(self, settings: PlanSettings) -> float:
        if self.setting is None:
            return float(self.fixed_threshold)
        return settings.threshold(self.name) * self.per_si

    def values(self, ctx) -> np.ndarray:
        raise NotImplementedError

    def applies(self, ctx) -> np.ndarray | None:
        """Samples the check holds on (None: every sample that has a value)."""
        return None

    def applies_to(self, ctx) -> bool:
        """Whether the check runs at all in this context (a collision check needs a scene)."""
        return True

    def violations(self, ctx, values: np.ndarray, threshold: float) -> np.ndarray:
        bad = values < threshold if self.sense == "min" else values > threshold + self.tolerance
        mask = self.applies(ctx)
        return bad if mask is None else bad & mask

    def worst(self, values: np.ndarray, a: int, b: int) -> int:
        part = values[a:b]
        return a + int(np.nanargmin(part) if self.sense == "min" else np.argmax(part))

    def details(self, ctx) -> tuple[str, ...] | None:
        """Per sample, what the value is about (e.g. "torch neck / layer WEB"); None when nothing to say."""
        return None

    def readings(self, ctx) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Per sample, the axis the value is about: (axis (N,) 0-based, its value (N,), its limit (N,)) in
        the `reading` unit; None for a check that is not about one axis."""
        return None

    def failure(self, location: Location, value, threshold, detail: str | None = None,
                axis: AxisReading | None = None, sample: int | None = None) -> Failure:
        hint = f"{detail}; {self.hint}" if detail else self.hint
        return Failure.at(location, self.name, value, threshold,
                          message(location, self.what, value, threshold, self.unit, hint, sense=self.sense, axis=axis),
                          unit=self.unit, axis=axis, sample=sample)

    def check(self, ctx, locate, groups=None) -> tuple[list[Failure], np.ndarray]:
        """(failures, values): one failure per stretch of failing samples (split where `groups` changes)."""
        threshold = self.threshold(ctx.settings)
        values = self.values(ctx)
        with np.errstate(invalid="ignore"):
            bad = self.violations(ctx, values, threshold)
        out = []
        details = self.details(ctx) if bad.any() else None
        readings = self.readings(ctx) if bad.any() else None
        for a, b in runs(bad, groups):
            worst = self.worst(values, a, b)
            axis = None
            if readings is not None:
                which, reading, limit = readings
                axis = AxisReading(int(which[worst]) + 1, self.reading[0], round(float(reading[worst]), 3),
                                   round(float(limit[worst]), 3), self.reading[1])
            out.append(self.failure(locate(worst), values[worst], threshold, None if details is None else details[worst],
                                    axis=axis, sample=int(worst)))
        return out, values

    def reduce(self, values: np.ndarray) -> float:
        """The segment's report value: the smallest (min sense) or largest (max sense) of its samples."""
        return float(np.nanmin(values) if self.sense == "min" else values.max())


class MarginConstraint(Constraint):
    """A singularity or limit margin of `compiler.margins`, read from the shared margin table."""

    margin_key = ""  # key in margin_table()
    marker = True
    scored = True

    def values(self, ctx: PathContext) -> np.ndarray:
        if ctx.margins is None:
            return np.full(len(ctx.q), np.nan)
        return np.where(ctx.reachable, ctx.margins[self.margin_key], np.nan)

    def applies(self, ctx: PathContext) -> np.ndarray:
        return ctx.reachable


class ClearanceConstraint(Constraint):
    """A collision clearance of the plan's collision scene (compiler/bodies.py), in mm: `which` is the
    Clearances field ("torch" or "links") it reads, with its closest pair as the detail."""

    which = ""
    unit = "mm"
    per_si = 1000.0  # m -> mm
    report_digits = 1
    marker = True

    def applies_to(self, ctx) -> bool:
        return ctx.scene is not None

    def values(self, ctx) -> np.ndarray:
        return np.where(ctx.reachable, getattr(ctx.clearances(), self.which) * self.per_si, np.nan)

    def details(self, ctx):
        return getattr(ctx.clearances(), f"{self.which}_pair")

    def applies(self, ctx) -> np.ndarray:
        return ctx.reachable


def message(location: Location | None, what: str, value, threshold, unit: str, hint: str, text: str | None = None,
            sense: str = "min", axis: AxisReading | None = None) -> str:
    """A failure's one line: where, what (value against threshold, or `text`; the axis it is about), and what to do."""
    if text is None:
        u = f" {unit}" if unit and unit != "ratio" else ""
        if value is None:
            text = f"{what} out of reach"
        elif unit == "ratio":
            text = f"{what} is {value * 100:.0f}%, above the allowed {threshold * 100:.0f}%"
        elif sense == "max":
            text = f"{what} is {value:.3g}{u}, above the allowed {threshold:.3g}{u}"
        else:
            text = f"{what} is {value:.3g}{u}, below the threshold {threshold:.3g}{u}"
    if axis is not None:
        text = f"{text}: {axis.text()}"
    where = location.where if location is not None else ""
    return f"{where}: {text} ({hint})" if where else f"{text} ({hint})"


def sequence_threshold(settings: PlanSettings) -> float:
    """m: clearances the sequence query measures exactly (the largest clearance threshold); above it
    a value may be a lower bound."""
    return max(settings.threshold("torch_clearance"), settings.threshold("link_clearance"))


def runs(mask: np.ndarray, groups=None) -> list[tuple[int, int]]:
    """[start, end) index ranges where `mask` is True, split where `groups` (N,) changes value."""
    if not mask.any():
        return []
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    out = list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))
    if groups is None:
        return out
    split = []
    for a, b in out:
        cuts = [a] + [int(i) + 1 for i in np.flatnonzero(groups[a + 1 : b] != groups[a : b - 1]) + a] + [b]
        split.extend(zip(cuts[:-1], cuts[1:]))
    return split


def margin_table(robot, q: np.ndarray, sigma_floor=None, sigma_runs=None) -> dict:
    """margins(robot, q) with every entry (N,) (a per-axis joint-limit distance reduced to its minimum)."""
    from compiler.margins import margins

    table = margins(robot, q, sigma_floor=sigma_floor, sigma_runs=sigma_runs)
    out = {}
    for key in ("wrist_deg", "shoulder_mm", "elbow_deg", "sigma_min", "joint_limit_deg"):
        value = np.asarray(table[key], dtype=float)
        out[key] = value.min(axis=-1) if value.ndim == 2 else value
    return out


def _discover() -> tuple[Constraint, ...]:
    """Every module of this package that defines `CONSTRAINT`, in the constraints' `order`."""
    found = []
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        constraint = getattr(module, "CONSTRAINT", None)
        if constraint is not None:
            found.append(constraint)
    found.sort(key=lambda c: (c.order, c.name))
    names = [c.name for c in found]
    if len(set(names)) != len(names):
        raise RuntimeError(f"two constraints share a name: {names}")
    return tuple(found)


CONSTRAINTS: tuple[Constraint, ...] = _discover()


def stage(name: str) -> tuple[Constraint, ...]:
    """The constraints of one stage (FRAMES, PATH, TRAJECTORY), in table order."""
    return tuple(c for c in CONSTRAINTS if c.stage == name)


def by_name(name: str) -> Constraint:
    for c in CONSTRAINTS:
        if c.name == name:
            return c
    raise KeyError(name)


def check_path(ctx: PathContext, locate, groups=None) -> tuple[list[Failure], dict]:
    """Every path-stage constraint on every sample of one path: (failures in table order, values by name)."""
    failures, values = [], {}
    for constraint in stage(PATH):
        if not constraint.applies_to(ctx):
            continue
        found, values[constraint.name] = constraint.check(ctx, locate, groups)
        if constraint.detail_key is not None:
            values[constraint.detail_key] = constraint.details(ctx)
        failures.extend(found)
    return failures, values


def score_function(robot, settings: PlanSettings, cap: float | None = None):
    """Normalised margin of configurations (n, 6) -> (n,): smallest margin / threshold (>= 1 passes).

    Over the scored (margin) constraints. With `cap` the score is min(score, cap), and sigma_min is
    worked out (by SVD) only where it can be the smallest: where it is certainly above cap and the
    other margins it cannot change the score, which is the same number either way.
    """
    scored = [c for c in CONSTRAINTS if c.scored]
    thresholds = {c.margin_key: c.threshold(settings) for c in scored}

    def sigma_floor(table: dict) -> np.ndarray:
        floor = np.full(len(table["wrist_deg"]), float(cap))
        for key, threshold in thresholds.items():
            if key != "sigma_min" and threshold > 0:
                value = np.asarray(table[key], dtype=float)
                floor = np.minimum(floor, (value.min(axis=-1) if value.ndim == 2 else value) / threshold)
        return floor * thresholds["sigma_min"]

    def score(q: np.ndarray) -> np.ndarray:
        floor = sigma_floor if cap is not None and thresholds.get("sigma_min", 0) > 0 else None
        table = margin_table(robot, q, sigma_floor=floor)
        worst = np.full(len(q), np.inf)
        for key, threshold in thresholds.items():
            if threshold > 0:
                worst = np.minimum(worst, table[key] / threshold)
        out = np.where(np.isfinite(worst), worst, 10.0)
        return out if cap is None else np.minimum(out, cap)

    return score
