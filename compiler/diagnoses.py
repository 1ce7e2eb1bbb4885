"""Diagnoses of a failed plan: the cause a failure's own check cannot see, said before or instead of its advice.

A gap between two path ends, a drawing in other units than it was read in, and whether a restart can help.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from compiler import constraints
from compiler.constraints import Role, Stage
from compiler.search.configurations import flange_poses, tcp_poses, turn_grid

# the unit mix-ups a drawing's size shows: inch read as mm (25.4), cm as mm (10), m as mm (1000), and back
UNIT_FACTORS = (25.4, 10.0, 1000.0, 1.0 / 25.4, 0.1, 0.001)
# mm per unit of the units a drawing can probably be in, with how a DXF's $INSUNITS says each
_UNITS = {1.0: ("mm", "millimetres", 4), 10.0: ("cm", "centimetres", 5), 1000.0: ("m", "metres", 6),
          25.4: ("inch", "inches", 1)}
RESTART_SAMPLES = 2000  # samples of a failing path solved at every turn to see that some configuration reaches
UNIT_SAMPLES = 600  # weld samples (spread over the whole drawing) the unit test solves IK on, at each factor


def gap_note(gap) -> str:
    """The gap as the first words of a failure it may cause."""
    source = gap.sources[0]
    where = f"{source.file}:{source.line}" if source.line is not None else source.file
    return (f"{where}, layer {source.layer!r}: a gap of {gap.gap_mm:.3g} mm between path ends, beyond the join "
            f"tolerance {gap.join_tol_mm:g} mm, is the likely cause (join them with --join-tol-mm "
            f"{gap.joining_tol_mm:g}, or draw the ends onto each other); then")


def name_gaps(failures, program, paths) -> list:
    """Failures on a path with a gap at an end (`WeldProgram.gaps`), the gap named first in their message.

    A path is matched to a gap by the entities at its ends (their `Source`), so the paths of a weld
    split by restarts keep the gap of the drawn path."""
    at_entity = {}
    for gap in program.gaps:
        for source in gap.sources:
            at_entity.setdefault(source, gap)
    if not at_entity:
        return list(failures)
    notes: dict[int, str | None] = {}
    out = []
    for failure in failures:
        number = failure.path
        if number is None or not 0 < number <= len(paths):
            out.append(failure)
            continue
        if number not in notes:
            segments = paths[number - 1].path.segments
            gap = next((at_entity[s.source] for s in (segments[0], segments[-1]) if s.source in at_entity), None)
            notes[number] = None if gap is None else gap_note(gap)
        note = notes[number]
        out.append(failure if note is None else replace(failure, message=f"{note}: {failure.message}"))
    return out


def _reach_any(cell, p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """(N,) True where some branch at some turn of the torch's range reaches the TCP pose (p, R)."""
    robot, settings = cell.robot, cell.settings
    out = np.zeros(len(p), dtype=bool)
    for phi in turn_grid(settings.turn_rad, settings.turn_step_rad):
        q = robot.ik(flange_poses(tcp_poses(p, R, np.full(len(p), phi)), cell.wobj, cell.tool.tcp))
        out |= ~np.isnan(q).any(axis=-1).all(axis=-1)
    return out


def _checked_by(failure):
    """The table's constraint a failure names, or None for a failure no constraint made."""
    try:
        return constraints.by_name(failure.check)
    except KeyError:
        return None


def _cured_by_no_configuration(failure) -> bool:
    """A failure no other configuration of the arm cures: the torch's pose along the seam is the drawing's
    whatever the arm does (the torch-frame stage), and a body in the way (a clearance) stays in the way of
    every part of a split path."""
    check = _checked_by(failure)
    return check is not None and (check.stage == Stage.FRAMES or Role.CLEARANCE in check.roles)


def _is_reach(failure) -> bool:
    check = _checked_by(failure)
    return check is not None and Role.REACH in check.roles


def restart_can_help(pm, failures, cell) -> bool:
    """Whether splitting path `pm` with restarts can cure its failures: a restart changes the arm's
    configuration between parts, so it helps only where every sample is reachable by some configuration
    (docs/planner.md, "Restarts": configuration changes and joint-limit wraps along the path) and nothing
    the torch or the arm meets is in the way."""
    own = [f for f in failures if f.path == pm.index + 1]
    if any(_cured_by_no_configuration(f) for f in own):
        return False
    n = len(pm.samples.p)
    # samples are at most 1 mm apart: every few mm is enough to tell a stretch out of reach
    pick = np.unique(np.linspace(0, n - 1, min(n, RESTART_SAMPLES)).round().astype(int))
    return bool(_reach_any(cell, pm.samples.p[pick], pm.samples.R[pick]).all())


def unit_hint(program, paths, failures, cell) -> str | None:
    """Which unit a drawing is probably in when its welds are out of reach as read, or None.

    Decided so: a `reach` failure is in the plan; some weld samples (up to UNIT_SAMPLES spread over
    the drawing) no configuration reaches as read; scaled about the work object's origin by one of
    UNIT_FACTORS (orientations kept) every one of them is reached, and the scaled drawing is in a
    unit a drawing is drawn in. A unitless drawing (read as mm) may be in any of them; a drawing whose
    units are stated ($INSUNITS) is doubted only when its part, read so, is larger than the robot's
    whole reach (twice the reach across): a smaller part out of reach is more likely placed wrong.
    """
    if not any(_is_reach(f) for f in failures):
        return None
    welds = [(pm.samples.p[pm.weld_mask], pm.samples.R[pm.weld_mask]) for pm in paths]
    p = np.concatenate([w[0] for w in welds] or [np.zeros((0, 3))])
    R = np.concatenate([w[1] for w in welds] or [np.zeros((0, 3, 3))])
    if not len(p):
        return None
    pick = np.unique(np.linspace(0, len(p) - 1, min(len(p), UNIT_SAMPLES)).round().astype(int))
    p, R = p[pick], R[pick]
    if _reach_any(cell, p, R).all():
        return None
    for factor, probable in _units_to_try(program, p, cell):
        if _reach_any(cell, p * factor, R).all():
            return _unit_advice(program, probable, factor)
    return None


def _units_to_try(program, points, cell, shrink_only: bool = False):
    """(factor, unit) of the units the drawing may really be in, in UNIT_FACTORS' order: any for a
    unitless drawing; for stated units only a smaller one, and only when the part as read is larger
    than the robot's whole reach (twice the reach across)."""
    unitless = program.units == "unitless"
    read_mm = float(program.mm_per_unit)
    size_m = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
    for factor in UNIT_FACTORS:
        probable = _UNITS.get(round(read_mm * factor, 6))
        if probable is None or (shrink_only and factor >= 1.0):
            continue
        if not unitless and not (factor < 1.0 and size_m > 2.0 * cell.robot.reach_m):
            continue
        yield factor, probable


def unit_hint_far(program, points_wobj: np.ndarray, cell, bound_m: float) -> str | None:
    """`unit_hint` for a drawing refused before it is sampled (a point beyond any reach): the unit
    whose scale (about the work object's origin) brings every drawn point within `bound_m` of the
    robot's base, by the same rules for unitless and stated units; None when no unit does."""
    if not len(points_wobj):
        return None
    # a drawing too far away is not brought nearer by growing it
    for factor, probable in _units_to_try(program, points_wobj, cell, shrink_only=True):
        base = points_wobj * factor @ cell.wobj[:3, :3].T + cell.wobj[:3, 3]
        if np.linalg.norm(base, axis=1).max() <= bound_m:
            return _unit_advice(program, probable, factor, what="every point is within the arm's reach")
    return None


def _unit_advice(program, probable, factor, what: str = "every weld is in reach") -> str:
    unitless = program.units == "unitless"
    name, plural, insunits = probable
    scale = f"{factor:g} times" if factor > 1.0 else f"1/{1.0 / factor:g} of"
    dxf = program.source_file.lower().endswith(".dxf")
    if unitless:
        read = "the drawing has no units and was read as millimetres"
    else:
        read = f"the drawing says it is in {program.units}" + (" ($INSUNITS)" if dxf else "")
    state = (f"give --units {name} and set $INSUNITS to {insunits} ({plural}) in the drawing" if dxf
             else f"give --units {name}" if unitless else f"export the file again in {plural}")
    return f"{read}, but at {scale} that size {what}: it is probably in {plural} ({state})"
