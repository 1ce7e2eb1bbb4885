"""Hand-built planned programs for the postprocessor tests (no planner needed).

The book's sequence: home, joint move, linear approach, linear weld, circular weld, escape, home; targets from the robot's own FK.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from compiler.records import PlanReport
from compiler.program import (ArcControl, Cell, Motion, MotionKind, PlannedProgram, Role, Target, ToolData,
                              Trajectory)
from compiler.robot.description import get_robot
from importers.ir import Source, WeldLabel
from cad2robot.core.units import deg_to_rad

# joint values (deg, controller convention) of the programmed points, all inside every robot's range
JOINTS_DEG = {
    "home": [0.0, 0.0, 0.0, 0.0, 30.0, 0.0],
    "p0": [10.0, 15.0, 5.0, 5.0, 50.0, -10.0],
    "p1": [12.0, 20.0, 10.0, 4.0, 55.0, -12.0],
    "p2": [-8.0, 22.0, 12.0, -100.0, 60.0, 95.0],  # axis 4 and 6 in other quadrants: confdata changes
    "via": [-14.0, 24.0, 13.0, -100.0, -40.0, 100.0],  # axis 5 negative: wrist flipped
    "p3": [-20.0, 25.0, 15.0, -100.0, -45.0, 105.0],
    "p4": [-20.0, 10.0, 0.0, -100.0, -45.0, 105.0],
}

APPROACH = "WELD 1 0 0 0 100 0"
WELD = "WELD 0 150.0 21.3 10 0"
ARC_WELD = "WELD 0 160 22 6.5 8 0"
ESCAPE = "WELD 1 0 0 0 100 50"


def label(text: str) -> WeldLabel:
    """A WeldLabel read by hand from `WELD <type> <current> <voltage> [<wire>] <speed mm/s> <zone mm>`."""
    numbers = [float(w) for w in text.split()[1:]]
    if len(numbers) == 5:  # the 5-number form has no wire feed
        numbers.insert(3, 0.0)
    kind, current, voltage, wire, speed, zone = numbers
    return WeldLabel(type=int(kind), current_a=current, voltage_v=voltage,
                     wire_feed_m_min=None if wire == 0 else wire, speed_m_s=speed * 1e-3, zone_m=zone * 1e-3,
                     text=text)


def tcp_pose() -> np.ndarray:
    """Torch: 200 mm along the flange z axis, tilted 20 deg about the flange y axis."""
    angle = deg_to_rad(20.0)
    c, s = np.cos(angle), np.sin(angle)
    pose = np.eye(4)
    pose[:3, :3] = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    pose[:3, 3] = [0.030, 0.0, 0.200]
    return pose


def wobj_pose() -> np.ndarray:
    """Drawing origin 600 mm ahead, 200 mm left, 300 mm up, turned 90 deg about z."""
    pose = np.eye(4)
    pose[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    pose[:3, 3] = [0.600, 0.200, 0.300]
    return pose


def make_cell(robot, arc: ArcControl | None = None, arc_flavour: str | None = None) -> Cell:
    cell = Cell(robot=robot,
                tool=ToolData(name="torch", tcp=tcp_pose(), mass_kg=1.5, cog_m=np.array([0.0, 0.0, 0.1])),
                wobj=wobj_pose(), home_q=deg_to_rad(np.array(JOINTS_DEG["home"])), arc=arc or ArcControl(),
                # INFORM writes no V= without the pendant's unit (the shipped hp6 cell states it too)
                targets={"inform": {"speed_unit": "mm/s"}, "arla": {"arc_stop": "wired"}})
    return cell if arc_flavour is None else with_arc_flavour(cell, arc_flavour)


def with_arc_flavour(cell: Cell, flavour: str) -> Cell:
    """The cell with RAPID's arc flavour set in both RAPID targets' tables ([targets.rapid], [targets.rapid-s4c])."""
    return dataclasses.replace(cell, targets={**cell.targets, "rapid": {"arc_flavour": flavour},
                                              "rapid-s4c": {"arc_flavour": flavour}})


def target(robot, cell: Cell, name: str) -> Target:
    q = deg_to_rad(np.array(JOINTS_DEG[name]))
    pose = np.linalg.inv(cell.wobj) @ robot.fk(q) @ cell.tool.tcp
    return Target(pose=pose, q=q)


def make_program(robot_name: str = "irb1400", *, layers: dict[str, str] | None = None,
                 arc: ArcControl | None = None, arc_flavour: str | None = None, name: str = "book_weld",
                 source_file: str = "samples/book_weld.dxf") -> PlannedProgram:
    """The small program of every postprocessor test; `layers` renames the four layers (hostile names)."""
    robot = get_robot(robot_name)
    cell = make_cell(robot, arc, arc_flavour)
    layer = {"approach": APPROACH, "weld": WELD, "arc": ARC_WELD, "escape": ESCAPE, **(layers or {})}
    t = {key: target(robot, cell, key) for key in JOINTS_DEG}
    home = Target(pose=t["home"].pose, q=t["home"].q)  # a distinct object with equal values: one point

    def src(kind: str, line: int, entity: str = "LINE") -> Source:
        return Source(file=source_file, layer=layer[kind], entity=entity, handle=None, line=line)

    def lab(kind: str) -> WeldLabel:
        base = label({"approach": APPROACH, "weld": WELD, "arc": ARC_WELD, "escape": ESCAPE}[kind])
        return WeldLabel(base.type, base.current_a, base.voltage_v, base.wire_feed_m_min, base.speed_m_s,
                         base.zone_m, layer[kind])

    motions = (
        Motion(MotionKind.ABS_JOINT, Role.HOME, t["home"], 0.5, 0.0, False, joint_speed_fraction=0.5),
        Motion(MotionKind.JOINT, Role.TRANSIT, t["p0"], 0.5, 0.02, False, joint_speed_fraction=0.5),
        Motion(MotionKind.LINEAR, Role.APPROACH, t["p1"], 0.1, 0.0, False, lab("approach"),
               source=src("approach", 100), path_index=0, segment_index=0),
        Motion(MotionKind.LINEAR, Role.WELD, t["p2"], 0.01, 0.0, True, lab("weld"),
               source=src("weld", 120), path_index=0, segment_index=1),
        Motion(MotionKind.CIRCULAR, Role.WELD, t["p3"], 0.008, 0.0, True, lab("arc"), via=t["via"],
               source=src("arc", 140, "ARC"), path_index=0, segment_index=2),
        Motion(MotionKind.LINEAR, Role.ESCAPE, t["p4"], 0.1, 0.05, False, lab("escape"),
               source=src("escape", 160), path_index=0, segment_index=3),
        Motion(MotionKind.ABS_JOINT, Role.HOME, home, 0.5, 0.0, False, joint_speed_fraction=0.5),
    )
    n = 3
    trajectory = Trajectory(t=np.arange(n) * 0.004, q=np.zeros((n, 6)), qd=np.zeros((n, 6)),
                            qdd=np.zeros((n, 6)), motion=np.zeros(n, dtype=int))
    return PlannedProgram(name=name, source_file=source_file, robot=robot, cell=cell, motions=motions,
                          trajectory=trajectory, report=PlanReport(robot=robot.name))


def file_name(target: str, wanted: str = "book_weld", simulate: bool = False) -> str:
    """The file a target writes for a program named `wanted` (names themselves: tests/test_post_names.py)."""
    from postprocessors import registry

    emitter = registry.get_target(target)
    return emitter.name_rules.derived(wanted, simulate=simulate) + emitter.file_suffix


def with_wire_feed(planned: PlannedProgram, wire_feed_m_min: float = 7.0) -> PlannedProgram:
    """The same program with a wire feed on every weld label that has none (Arcware needs one)."""
    import dataclasses

    motions = tuple(dataclasses.replace(m, label=dataclasses.replace(m.label, wire_feed_m_min=wire_feed_m_min))
                    if m.arc_on and m.label.wire_feed_m_min is None else m for m in planned.motions)
    return dataclasses.replace(planned, motions=motions)
