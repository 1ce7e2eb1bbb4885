"""The constraint table: every per-sample check of a plan, one object per file of this package.

A constraint says what it needs (its stage), its threshold and cell key, its values per sample, its
failure text and its report column; the planner, the report, `check`'s table and the preview's
markers all read this one table (docs/architecture.md shows how to add one).
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field, fields
from enum import Enum
from functools import cached_property
from types import MappingProxyType
from typing import Mapping

import numpy as np

from compiler.records import AxisReading, Failure, Location
from compiler.cell.settings import PlanSettings, Threshold

class Stage(str, Enum):
    """What a constraint's values are computed from (a str, so it also reads as its old plain name)."""

    FRAMES = "frames"  # the torch frames of a path, before any joint solution (per path sample)
    SEARCH = "search"  # the configuration search itself: no branch covers a path (said by the search, per path)
    PATH = "path"  # a path's joint solution (per path sample)
    TRAJECTORY = "trajectory"  # the timed trajectory (per time step)


class Sense(str, Enum):
    """Which side of the threshold fails: MIN, a value below it (margins); MAX, above it (ratios)."""

    MIN = "min"
    MAX = "max"


FRAMES, SEARCH, PATH, TRAJECTORY = Stage.FRAMES, Stage.SEARCH, Stage.PATH, Stage.TRAJECTORY


class Role(Enum):
    """What the planner asks a constraint for, besides checking it: the search, the transits, the
    collision scene and the report find their constraints by role, never by name."""

    SCORED = "scored"  # the configuration search maximises value / threshold (the margins)
    NAMED_SINGULARITY = "named singularity"  # the reason the search gives where a branch gives out at its edge
    JOINT_RANGE = "joint range"  # the room kept from the joint limits (wrist unwrapping, the sampling planner)
    JOINT_RATE = "joint rate"  # the joint speed a path's TCP speed needs: the search's moves, the air slow-down
    CLEARANCE = "clearance"  # a collision clearance of one body kind (`ClearanceConstraint.body_kind`)
    REACH = "reach"  # the chosen configuration exists at every sample
    CONFIGURATION = "configuration"  # one configuration covers the whole path


@dataclass(frozen=True, eq=False)
class MarginTable:
    """The margins of `compiler.robot.margins` per sample (N,), a per-axis joint-limit distance reduced to its minimum."""

    wrist_deg: np.ndarray
    shoulder_mm: np.ndarray
    elbow_deg: np.ndarray
    sigma_min: np.ndarray
    joint_limit_deg: np.ndarray

    def part(self, start: int, stop: int) -> "MarginTable":
        """The samples start..stop-1 (one path of a batch tabled together)."""
        return MarginTable(*(getattr(self, f.name)[start:stop] for f in fields(self)))


@dataclass(eq=False)
class PathContext:
    """What the path-stage constraints read: one path's joint solution and its samples.

    `margins` is the margin table (reduced per sample), made once and shared by the margin
    constraints; `reachable` marks samples where the branch exists (q not NaN). `measured`: the
    scene's clearances at these very q when they were measured already (with a batch).
    """

    robot: object
    settings: PlanSettings
    q: np.ndarray  # (N, 6), NaN where the branch does not reach
    s: np.ndarray  # (N,) path parameter
    speed: np.ndarray  # (N,) TCP speed the sample is driven at
    weld_mask: np.ndarray  # (N,) arc on
    margins: MarginTable | None = None
    scene: object | None = None  # compiler.collision.bodies.CollisionScene (None: collision not checked)
    near_seam: np.ndarray | None = None  # (N,) where the torch's exempt tip may touch the work
    # the samples run in order along one motion: clearances well above the threshold may be bounds
    sequence: bool = True
    poses: np.ndarray | None = None  # (N, 4, 4) TCP poses in the work object, when known
    measured: object | None = None  # compiler.collision.bodies.Clearances at these q, when measured already
    reachable: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.reachable = ~np.isnan(self.q).any(axis=1)
        if self.margins is None and self.reachable.any():
            self.margins = margin_table(self.robot, np.where(self.reachable[:, None], self.q, 0.0))

    @property
    def q_or_zero(self) -> np.ndarray:
        return np.where(self.reachable[:, None], self.q, 0.0)

    def clearances(self):
        """The collision scene's clearances at every sample (measured once, shared by the clearance checks)."""
        if self.measured is None:
            from compiler.collision.bodies import clearances

            near = self.weld_mask if self.near_seam is None else self.near_seam
            # the samples of one path in order: the sequence query may skip what is provably clear
            self.measured = clearances(self.scene, self.q_or_zero, near,
                                       sequence=self.scene.sequence_threshold if self.sequence else None)
        return self.measured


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

    `sense` MIN: a value below the threshold fails (margins); MAX: above it fails (ratios).
    Thresholds and values are in `unit` (deg, mm, "" or "ratio"): SI x `per_si`.
    """

    name = ""  # check name in failures and the key of its threshold in PlanSettings.thresholds
    order = 100  # place in the table: failures, report columns and `check`'s table follow it
    stage = Stage.PATH
    roles: frozenset[Role] = frozenset()  # what else the planner asks it for (`Role`)
    what = ""  # in the failure text: "<what> is 3.2 deg, below the threshold 5 deg"
    hint = ""  # what to do, in the failure text
    unit = ""
    sense = Sense.MIN
    per_si = 1.0  # SI threshold -> unit (1 / DEG for degrees)
    setting: Threshold | None = None  # its [thresholds] key in the cell file; None: a fixed threshold
    fixed_threshold: float | None = None  # the threshold (in `unit`) when it has no cell key (None: none at all)
    report_key: str | None = None  # column in report.json segments (min or max over the segment)
    report_digits = 3
    table: tuple[str, str, float] | None = None  # (header, format, scale) of its column in `check`'s table
    marker = False  # the preview marks samples within 150 % of the threshold
    marker_on_joint_moves = False  # ... also on joint moves (else only on Cartesian motions)
    tolerance = 0.0  # a MAX value fails above threshold + tolerance
    detail_key: str | None = None  # report column naming what the worst sample is about (e.g. the closest pair)
    reading: tuple[str, str] | None = None  # (quantity, unit) of the axis a failure names (`readings`)

    @property
    def scored(self) -> bool:
        """The configuration search maximises value / threshold (`Role.SCORED`)."""
        return Role.SCORED in self.roles

    def threshold(self, settings: PlanSettings) -> float | None:
        if self.setting is None:
            return None if self.fixed_threshold is None else float(self.fixed_threshold)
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
        bad = values < threshold if self.sense == Sense.MIN else values > threshold + self.tolerance
        mask = self.applies(ctx)
        return bad if mask is None else bad & mask

    def worst(self, values: np.ndarray, a: int, b: int) -> int:
        part = values[a:b]
        return a + int(np.nanargmin(part) if self.sense == Sense.MIN else np.argmax(part))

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
                          message(location, hint, Measured(self.what, value, threshold, self.unit, self.sense, axis)),
                          unit=self.unit, axis=axis, sample=sample)

    def check(self, ctx, locate, groups=None, threshold=None) -> tuple[list[Failure], np.ndarray]:
        """(failures, values): one failure per stretch of failing samples (split where `groups` changes).

        `threshold` in `unit`, as bound (`Bound`); None: the cell's, from the context's settings."""
        threshold = self.threshold(ctx.settings) if threshold is None else threshold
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
        """The segment's report value: the smallest (MIN sense) or largest (MAX sense) of its samples."""
        return float(np.nanmin(values) if self.sense == Sense.MIN else values.max())


class MarginConstraint(Constraint):
    """A singularity or limit margin of `compiler.robot.margins`, read from the shared margin table."""

    margin_key = ""  # the MarginTable field it reads
    marker = True
    roles = frozenset({Role.SCORED})

    def values(self, ctx: PathContext) -> np.ndarray:
        if ctx.margins is None:
            return np.full(len(ctx.q), np.nan)
        return np.where(ctx.reachable, getattr(ctx.margins, self.margin_key), np.nan)

    def applies(self, ctx: PathContext) -> np.ndarray:
        return ctx.reachable

    def passed_singularity(self, location: Location, value: float, threshold: float) -> Failure:
        """What the search says where a branch gives out and this margin is below its threshold at the
        branch's last sample: the path passes the singularity (`Role.NAMED_SINGULARITY`)."""
        return Failure.at(location, self.name, value, threshold, message(
            location, self.hint + "; the path passes the singularity and would need a configuration change there",
            Measured(self.what, value, threshold, self.unit)))


class ClearanceConstraint(Constraint):
    """A collision clearance of the plan's collision scene (compiler/collision/bodies.py), in mm, of the bodies of
    one kind (`body_kind`, a `compiler.collision.bodies.BodyKind`: which bodies, measured against what), with
    its closest pair as the detail. The scene is built from the body kinds of the table's clearances."""

    body_kind = None  # compiler.collision.bodies.BodyKind
    unit = "mm"
    per_si = 1000.0  # m -> mm
    report_digits = 1
    marker = True
    roles = frozenset({Role.CLEARANCE})

    def applies_to(self, ctx) -> bool:
        return ctx.scene is not None

    def values(self, ctx) -> np.ndarray:
        return np.where(ctx.reachable, ctx.clearances().of(self.body_kind) * self.per_si, np.nan)

    def details(self, ctx):
        return ctx.clearances().pairs_of(self.body_kind)

    def applies(self, ctx) -> np.ndarray:
        return ctx.reachable


@dataclass(frozen=True)
class Measured:
    """What a failure's message says was measured: the check's words, its value against its threshold
    (in `unit`; value None: out of reach), which side is allowed, and the axis it is about."""

    what: str
    value: float | None
    threshold: float | None
    unit: str
    sense: Sense = Sense.MIN
    axis: AxisReading | None = None

    def text(self) -> str:
        u = f" {self.unit}" if self.unit and self.unit != "ratio" else ""
        if self.value is None:
            text = f"{self.what} out of reach"
        elif self.unit == "ratio":
            text = f"{self.what} is {self.value * 100:.0f}%, above the allowed {self.threshold * 100:.0f}%"
        elif self.sense == Sense.MAX:
            text = f"{self.what} is {self.value:.3g}{u}, above the allowed {self.threshold:.3g}{u}"
        else:
            text = f"{self.what} is {self.value:.3g}{u}, below the threshold {self.threshold:.3g}{u}"
        return text if self.axis is None else f"{text}: {self.axis.text()}"


def message(location: Location | None, hint: str, measured: Measured | None = None, text: str | None = None) -> str:
    """A failure's one line: where, what (the `measured` value against its threshold, or `text`), and what to do."""
    if text is None:
        text = measured.text() if measured is not None else ""
    where = location.where if location is not None else ""
    return f"{where}: {text} ({hint})" if where else f"{text} ({hint})"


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


def margin_table(robot, q: np.ndarray, sigma_floor=None, sigma_runs=None) -> MarginTable:
    """margins(robot, q) as a MarginTable, every field (N,) (the per-axis joint-limit distance reduced to its minimum)."""
    from compiler.robot.margins import margins

    table = margins(robot, q, sigma_floor=sigma_floor, sigma_runs=sigma_runs)
    out = {}
    for f in fields(MarginTable):
        value = np.asarray(table[f.name], dtype=float)
        out[f.name] = value.min(axis=-1) if value.ndim == 2 else value
    return MarginTable(**out)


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


def stage(which: Stage) -> tuple[Constraint, ...]:
    """The constraints of one stage (FRAMES, SEARCH, PATH, TRAJECTORY), in table order."""
    return tuple(c for c in CONSTRAINTS if c.stage == which)


def by_name(name: str) -> Constraint:
    """The constraint a failure names (`Failure.check`): for code that holds a name read from a record."""
    for c in CONSTRAINTS:
        if c.name == name:
            return c
    raise KeyError(name)


# --------------------------------------------------------------------------- bound to a cell


@dataclass(frozen=True, eq=False)
class Bound:
    """A constraint bound to its threshold from the cell, the way toppra's algorithm receives its
    constraint objects with their limits: what the planner checks and asks by role."""

    constraint: Constraint
    threshold: float | None  # in the constraint's unit; None for the checks without one (reach, configuration)
    si: float | None  # the same in SI (m, rad, ratio), as the cell loader converted it

    @property
    def name(self) -> str:
        return self.constraint.name

    def has(self, role: Role) -> bool:
        return role in self.constraint.roles

    def check(self, ctx, locate, groups=None) -> tuple[list[Failure], np.ndarray]:
        return self.constraint.check(ctx, locate, groups, threshold=self.threshold)


@dataclass(frozen=True, eq=False)
class CheckedValues:
    """A path's values per sample of every path-stage constraint that ran (in its unit), and for those
    with a detail (the clearances' closest pair) what each sample's value is about. Asked by constraint."""

    values: Mapping[Constraint, np.ndarray] = field(default_factory=lambda: MappingProxyType({}))
    details: Mapping[Constraint, object] = field(default_factory=lambda: MappingProxyType({}))

    def __contains__(self, constraint) -> bool:
        return _plain(constraint) in self.values

    def of(self, constraint) -> np.ndarray:
        return self.values[_plain(constraint)]

    def detail_of(self, constraint):
        return self.details[_plain(constraint)]

    def scaled(self, constraint, factor: np.ndarray) -> "CheckedValues":
        """The same values, `constraint`'s multiplied by `factor` per sample (when it ran)."""
        c = _plain(constraint)
        if c not in self.values:
            return self
        values = dict(self.values)
        values[c] = values[c] * factor
        return CheckedValues(MappingProxyType(values), self.details)


def _plain(constraint) -> Constraint:
    return constraint.constraint if isinstance(constraint, Bound) else constraint


@dataclass(frozen=True, eq=False)
class ConstraintSet:
    """Every constraint of the table bound to one cell's thresholds, in table order: the list `plan()`
    works on. Stages, roles and the clearances are asked of it; nothing looks a check up by its name."""

    bound: tuple[Bound, ...]

    @cached_property
    def _by_stage(self) -> dict:
        return {which: tuple(b for b in self.bound if b.constraint.stage == which) for which in Stage}

    @cached_property
    def _by_role(self) -> dict:
        return {role: tuple(b for b in self.bound if b.has(role)) for role in Role}

    def stage(self, which: Stage) -> tuple[Bound, ...]:
        return self._by_stage[Stage(which)]

    def having(self, role: Role) -> tuple[Bound, ...]:
        return self._by_role[role]

    def one(self, role: Role) -> Bound | None:
        """The constraint of a role that has one at most (reach, joint range, joint rate ...), None when the table has none."""
        found = self.having(role)
        if len(found) > 1:
            raise RuntimeError(f"more than one constraint with the role {role.value}: {[b.name for b in found]}")
        return found[0] if found else None

    def checking(self, check: str) -> Bound | None:
        """The bound constraint a failure record names (`Failure.check`), None for one the table does not have."""
        return next((b for b in self.bound if b.name == check), None)

    @property
    def clearances(self) -> tuple[Bound, ...]:
        return self.having(Role.CLEARANCE)

    @property
    def sigma_floor(self) -> float:
        """The sigma_min threshold: the values below it (and each run's least) are all a path's checks need."""
        return next(b.threshold for b in self.having(Role.SCORED) if b.constraint.margin_key == "sigma_min")

    def margin_table(self, robot, q: np.ndarray, runs: np.ndarray | None = None) -> MarginTable:
        """The margin table of joint vectors q (N, 6); with `runs` (N,) (the check groups, -1: skip) sigma_min
        exactly only where a path's checks and report need it (each run's least and every value below its threshold)."""
        return margin_table(robot, q, sigma_runs=None if runs is None else (runs, self.sigma_floor))

    def check_path(self, ctx: PathContext, locate, groups=None) -> tuple[list[Failure], CheckedValues]:
        """Every path-stage constraint on every sample of one path: (failures in table order, the values)."""
        failures, values, details = [], {}, {}
        for bound in self.stage(Stage.PATH):
            if not bound.constraint.applies_to(ctx):
                continue
            found, values[bound.constraint] = bound.check(ctx, locate, groups)
            if bound.constraint.detail_key is not None:
                details[bound.constraint] = bound.constraint.details(ctx)
            failures.extend(found)
        return failures, CheckedValues(MappingProxyType(values), MappingProxyType(details))


_BOUND: dict = {}


def bind(settings: PlanSettings) -> ConstraintSet:
    """The table bound to the thresholds of `settings` (made once per settings object)."""
    hit = _BOUND.get(id(settings))
    if hit is not None and hit[0] is settings:
        return hit[1]
    out = ConstraintSet(tuple(Bound(c, c.threshold(settings), _si(c, settings)) for c in CONSTRAINTS))
    if len(_BOUND) >= 64:
        _BOUND.clear()
    _BOUND[id(settings)] = (settings, out)
    return out


def _si(constraint: Constraint, settings: PlanSettings) -> float | None:
    if constraint.setting is not None:
        return settings.threshold(constraint.name)
    return None if constraint.fixed_threshold is None else constraint.fixed_threshold / constraint.per_si


def check_path(ctx: PathContext, locate, groups=None) -> tuple[list[Failure], CheckedValues]:
    """`ConstraintSet.check_path` with the thresholds of the context's settings."""
    return bind(ctx.settings).check_path(ctx, locate, groups)


def score_function(robot, settings: PlanSettings, cap: float | None = None):
    """Normalised margin of configurations (n, 6) -> (n,): smallest margin / threshold (>= 1 passes).

    Over the scored (margin) constraints. With `cap` the score is min(score, cap), and sigma_min is
    worked out (by SVD) only where it can be the smallest: where it is certainly above cap and the
    other margins it cannot change the score, which is the same number either way.
    """
    thresholds = {b.constraint.margin_key: b.threshold for b in bind(settings).having(Role.SCORED)}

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
                worst = np.minimum(worst, getattr(table, key) / threshold)
        out = np.where(np.isfinite(worst), worst, 10.0)
        return out if cap is None else np.minimum(out, cap)

    return score
