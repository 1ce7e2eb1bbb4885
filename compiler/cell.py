"""Work-cell files: robot, torch, work object, home and planner settings, read from TOML.

Every field is validated here and converted to SI once; errors are `CellError` naming file and key.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import dataclass
from types import MappingProxyType
from importlib import resources
from pathlib import Path

import numpy as np

from compiler.errors import CellError
from compiler.constraints import CONSTRAINTS
from compiler.program import ArcControl, Cell, CollisionSettings, Fixture, ToolData, TorchBody
from compiler.settings import Field, PlanSettings
from cad2robot.core.units import DEG, MM, deg_to_rad, mm_to_m
from importers.errors import InputError
from importers.labels import parse_label
from importers.seams import SeamSettings
from cad2robot.core.spatial import rotation_from_euler_zyx as euler_zyx_to_matrix
from cad2robot.core.spatial import rotation_from_quaternion_wxyz as quat_to_matrix

CELL_DIR = "data/cells"


# section -> key -> field. Everything the file may say; anything else is a typo and is refused.
SCHEMA: dict[str, dict[str, Field]] = {
    "": {"robot": Field("string"), "name": Field("string")},
    "tool": {
        "name": Field("string"),
        "tcp_mm": Field("vec3"),
        "tcp_quat": Field("vec4"),
        "tcp_euler_zyx_deg": Field("vec3"),
        "mass_kg": Field("number", 0.0, 100.0),
        "cog_mm": Field("vec3"),
        "number": Field("int", 0, 64),
    },
    "wobj": {
        "name": Field("string"),
        "origin_mm": Field("vec3"),
        "quat": Field("vec4"),
        "euler_zyx_deg": Field("vec3"),
        "user_frame": Field("int", 0, 64),
    },
    "home": {"joints_deg": Field("vec6")},
    "torch": {
        "work_angle_deg": Field("number", -60.0, 60.0),
        "travel_angle_deg": Field("number", -45.0, 45.0),
        "turn_deg": Field("number", 0.0, 180.0),
        "turn_step_deg": Field("number", 1.0, 90.0),
        "turn_rate_deg_per_mm": Field("number", 0.01, 90.0),
        "approach_mm": Field("number", 1.0, 1000.0),
        "retract_mm": Field("number", 1.0, 1000.0),
        "approach_speed_mm_s": Field("number", 1.0, 1000.0),
    },
    "thresholds": {},  # filled from the constraints (compiler/constraints/): each declares its own key
    "joints": {
        "velocity_deg_s": Field("vec6"),
        "acceleration_deg_s2": Field("vec6"),
        "limits_deg": Field("limits6"),
        "joint_move_speed_ratio": Field("number", 0.01, 1.0),
    },
    "sampling": {
        "max_step_mm": Field("number", 0.01, 1.0),
        "max_step_deg": Field("number", 0.01, 1.0),
        "time_step_ms": Field("number", 0.5, 100.0),
        "ramp_mm": Field("number", 0.01, 1.99),
        "air_acceleration_m_s2": Field("number", 0.01, 100.0),
        "corner_deg": Field("number", 0.1, 30.0),
        "face_tolerance_mm": Field("number", 0.001, 10.0),
    },
    "arc": {
        "flavour": Field("string"),
        "arc_on_output": Field("string"),
        "current_output": Field("string"),
        "voltage_output": Field("string"),
        "wire_feed_output": Field("string"),
        "arc_ok_input": Field("string"),
        "schedule_base": Field("int", 0, 9999),
    },
}
SCHEMA["weld"] = {  # what may be done to a weld the robot cannot make in one go
    "allow_restarts": Field("bool"),
    "restart_overlap_mm": Field("number", 0.0, 100.0),
}
SCHEMA["collision"] = {
    "enabled": Field("bool"),
    "nozzle_exempt_mm": Field("number", 0.0, 100.0),
    "detour_height_mm": Field("number", 0.0, 2000.0),
    "clearance_plane_mm": Field("number", -10000.0, 10000.0),
}
SCHEMA["seams"] = {  # --detect-seams (importers/seams.py, docs/seams.md)
    "default_label": Field("string"),
    "min_angle_deg": Field("number", 1.0, 179.0),
    "max_angle_deg": Field("number", 1.0, 179.0),
    "min_length_mm": Field("number", 0.0, 100000.0),
    "corner_deg": Field("number", 1.0, 180.0),
    "corner_setback_mm": Field("number", 0.1, 1000.0),
}
for _c in CONSTRAINTS:
    if _c.setting is not None:
        SCHEMA.setdefault(_c.setting.section, {})[_c.setting.key] = _c.setting.field

# arrays of tables ([[name]]): each entry checked against its own keys
TABLES: dict[str, dict[str, Field]] = {
    "torch_body": {  # the torch as capsules in the flange frame, flange to wire tip
        "name": Field("string"),
        "from_mm": Field("vec3"),
        "to_mm": Field("vec3"),
        "radius_mm": Field("number", 0.0, 500.0),
    },
    "fixtures": {  # the welding table, clamps, jigs: boxes, cylinders or mesh files
        "name": Field("string"),
        "kind": Field("string"),  # "box", "cylinder" or "mesh"
        "frame": Field("string"),  # "wobj" (default: placed like the drawing) or "base" (robot base frame)
        "min_mm": Field("vec3"),  # box corners
        "max_mm": Field("vec3"),
        "from_mm": Field("vec3"),  # cylinder axis ends
        "to_mm": Field("vec3"),
        "radius_mm": Field("number", 0.0, 100000.0),
        "file": Field("string"),  # mesh file (any format trimesh reads), in mm
    },
}


def default_cell_path(robot_name: str) -> Path:
    """The shipped default cell of a robot, `compiler/data/cells/<robot>.toml`."""
    from compiler.robots import robot_key

    name = robot_key(robot_name)
    return Path(str(resources.files("compiler").joinpath(f"{CELL_DIR}/{name}.toml")))


def _pose(origin_m, rotation) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = origin_m
    return pose


class _Reader:
    def __init__(self, data: dict, file: str, target_schemas: dict | None, overridden=frozenset()):
        self.data, self.file = data, file
        self.overridden = overridden  # "section.key" given as overrides, not by the file
        self.target_schemas = target_schemas
        for section, body in data.items():
            if section == "targets":
                self._check_targets(body)
            elif section in TABLES:
                if not isinstance(body, list) or not all(isinstance(entry, dict) for entry in body):
                    self.fail(section, f"expected [[{section}]] tables", "see docs/cell.md")
                for k, entry in enumerate(body):
                    for key in entry:
                        if key not in TABLES[section]:
                            self.fail(f"{section}[{k}].{key}", "unknown key",
                                      f"known in [[{section}]]: {', '.join(TABLES[section])}")
            elif isinstance(body, dict):
                if section not in SCHEMA:
                    self.fail(section, f"unknown section [{section}]", f"known: {', '.join(s for s in SCHEMA if s)}")
                for key in body:
                    if key not in SCHEMA[section]:
                        self.fail(f"{section}.{key}", "unknown key", f"known in [{section}]: {', '.join(SCHEMA[section])}")
            elif section not in SCHEMA[""]:
                self.fail(section, "unknown key", "top-level keys are robot and name; the rest go in sections")

    def _check_targets(self, body) -> None:
        if not isinstance(body, dict):
            self.fail("targets", "expected tables [targets.<name>]", "see docs/cell.md")
        if self.target_schemas is None:
            self.fail("targets", "target settings can only be checked against the installed targets",
                      "load the cell with cad2robot.load_cell (the CLI does)")
        for target, table in body.items():
            if target not in self.target_schemas:
                known = ", ".join(sorted(self.target_schemas))
                self.fail(f"targets.{target}", "unknown target", f"installed targets: {known}")
            if not isinstance(table, dict):
                self.fail(f"targets.{target}", "expected a table of settings")
            schema = self.target_schemas[target]
            for key in table:
                if key not in schema:
                    known = ", ".join(schema) or "(none: this target has no settings)"
                    self.fail(f"targets.{target}.{key}", "unknown key", f"known in [targets.{target}]: {known}")

    def targets(self) -> dict:
        """Every [targets.<name>] table, each value checked against its emitter's declaration."""
        out = {}
        for target, table in self.data.get("targets", {}).items():
            schema = self.target_schemas[target]
            out[target] = MappingProxyType({key: self.value(schema[key], table[key], f"targets.{target}.{key}")
                                            for key in table})
        return MappingProxyType(out)

    def entries(self, section: str) -> list[dict]:
        """The [[section]] tables, each key checked and converted like a section's."""
        out = []
        for k, entry in enumerate(self.data.get(section, [])):
            out.append({key: self.value(TABLES[section][key], value, f"{section}[{k}].{key}")
                        for key, value in entry.items()})
        return out

    def fail(self, key: str, what: str, hint: str | None = None):
        if key in self.overridden:
            # the value came from the caller (a CLI flag, a load_cell keyword), not from the file
            error = CellError(f"override '{key}': {what}", hint=hint)
            error.override_key, error.what = key, what
            raise error
        raise CellError(f"key '{key}': {what}", file=self.file, hint=hint)

    def get(self, section: str, key: str, default=None):
        body = self.data if section == "" else self.data.get(section, {})
        if key not in body:
            return default
        return self.value(SCHEMA[section][key], body[key], f"{section}.{key}" if section else key)

    def value(self, spec: Field, value, name: str):
        if spec.kind == "string":
            if not isinstance(value, str) or not value.strip():
                self.fail(name, f"expected a non-empty string, got {value!r}")
            if spec.choices and value not in spec.choices:
                self.fail(name, f"{value!r} is not one of {', '.join(repr(c) for c in spec.choices)}")
            return value
        if spec.kind == "bool":
            if not isinstance(value, bool):
                self.fail(name, f"expected true or false, got {value!r}")
            return value
        if spec.kind in ("number", "int"):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                self.fail(name, f"expected a number, got {value!r}")
            if spec.kind == "int" and not isinstance(value, int):
                self.fail(name, f"expected a whole number, got {value!r}")
            if (spec.lo is not None and value < spec.lo) or (spec.hi is not None and value > spec.hi):
                self.fail(name, f"{value} is outside [{spec.lo}, {spec.hi}]")
            return value
        if spec.kind == "numbers":
            ok = isinstance(value, list) and (spec.size is None or len(value) == spec.size) and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)
            if not ok:
                count = f"{spec.size} " if spec.size is not None else ""
                self.fail(name, f"expected a list of {count}numbers, got {value!r}")
            for v in value:
                if (spec.lo is not None and v < spec.lo) or (spec.hi is not None and v > spec.hi):
                    self.fail(name, f"{v} is outside [{spec.lo}, {spec.hi}]")
            if spec.increasing and any(b <= a for a, b in zip(value, value[1:])):
                self.fail(name, f"the values must increase, got {value!r}")
            return tuple(float(v) for v in value)
        size = {"vec3": 3, "vec4": 4, "vec6": 6, "limits6": 6}[spec.kind]
        ok = isinstance(value, list) and len(value) == size
        if ok and spec.kind == "limits6":
            ok = all(isinstance(row, list) and len(row) == 2 for row in value)
            flat = [v for row in value for v in row] if ok else []
        else:
            flat = value if ok else []
        ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in flat)
        if not ok:
            shape = "6 pairs [lower, upper]" if spec.kind == "limits6" else f"a list of {size} numbers"
            self.fail(name, f"expected {shape}, got {value!r}")
        return np.array(value, dtype=float)


def _rotation(reader: _Reader, section: str, quat_key: str, euler_key: str) -> np.ndarray:
    quat, euler = reader.get(section, quat_key), reader.get(section, euler_key)
    if quat is not None and euler is not None:
        reader.fail(f"{section}.{quat_key}", f"give either {quat_key} or {euler_key}, not both")
    if quat is not None:
        norm = float(np.linalg.norm(quat))
        if abs(norm - 1.0) > 1e-3:
            reader.fail(f"{section}.{quat_key}", f"quaternion [w, x, y, z] must have unit length, has {norm:.6f}")
        return quat_to_matrix(quat)
    if euler is not None:
        return euler_zyx_to_matrix(deg_to_rad(euler))
    return np.eye(3)


def load_cell(path: str | Path | None = None, *, robot_name: str | None = None, overrides: dict | None = None,
              target_schemas: dict[str, dict[str, Field]] | None = None) -> Cell:
    """Read a cell file (or the robot's default cell) -> Cell, holding its robot with the cell's limits.

    `overrides` maps "section.key" to values in the file's units (mm, deg), as the CLI flags give
    them; they replace what the file says before validation. `target_schemas` (target name ->
    key -> Field) declares the `[targets.<name>]` keys; the installed emitters give it
    (`cad2robot.load_cell` passes it). Without it a cell with a [targets] table is refused.
    """
    from compiler.robots import get_robot, robot_key

    if path is None:
        if robot_name is None:
            raise CellError("no robot and no cell file given", hint="pass --robot NAME or --cell FILE")
        get_robot(robot_name)  # an unknown robot is said as such, with the known ones
        path = default_cell_path(robot_name)
        if not path.is_file():
            raise CellError(f"no default cell for robot {robot_name!r}", hint="pass --cell FILE")
    path = Path(path)
    file = str(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CellError("cell file not found", file=file, hint="check the --cell path") from None
    except (OSError, UnicodeDecodeError) as error:
        raise CellError(f"cannot read the cell file: {error}", file=file) from None
    except tomllib.TOMLDecodeError as error:
        raise CellError(f"not valid TOML: {error}", file=file, hint="see docs/cell.md for the format") from None
    for dotted, value in (overrides or {}).items():
        if value is None:
            continue
        section, _, key = dotted.rpartition(".")
        (data.setdefault(section, {}) if section else data)[key] = value
    reader = _Reader(data, file, target_schemas,
                     frozenset(k for k, v in (overrides or {}).items() if v is not None))

    cell_robot = reader.get("", "robot")
    if robot_name is not None and cell_robot is not None:
        if robot_key(robot_name) != robot_key(cell_robot):
            reader.fail("robot", f"the cell is for {cell_robot!r}, the command asks for {robot_name!r}",
                        "drop --robot, or pass a cell for that robot")
    name = robot_name or cell_robot
    if name is None:
        reader.fail("robot", "no robot given", "set robot = \"irb1400\" in the file or pass --robot")
    try:
        robot = get_robot(name)
    except CellError as error:
        raise CellError(f"key 'robot': {error.message}", file=file, hint=error.hint) from None
    except (KeyError, ValueError) as error:
        raise CellError(f"key 'robot': unknown robot {name!r} ({error})", file=file,
                        hint="`cad2robot robots` lists the models") from None

    tcp = _pose(mm_to_m(reader.get("tool", "tcp_mm", np.zeros(3))), _rotation(reader, "tool", "tcp_quat", "tcp_euler_zyx_deg"))
    tool = ToolData(
        name=reader.get("tool", "name", "tWeldGun"),
        tcp=tcp,
        mass_kg=float(reader.get("tool", "mass_kg", 1.0)),
        cog_m=mm_to_m(reader.get("tool", "cog_mm", np.zeros(3))),
    )
    wobj = _pose(mm_to_m(reader.get("wobj", "origin_mm", np.zeros(3))), _rotation(reader, "wobj", "quat", "euler_zyx_deg"))

    velocity = reader.get("joints", "velocity_deg_s")
    acceleration = reader.get("joints", "acceleration_deg_s2")
    limits = reader.get("joints", "limits_deg")
    for key, value in (("velocity_deg_s", velocity), ("acceleration_deg_s2", acceleration)):
        if value is not None and not np.all(value > 0):
            reader.fail(f"joints.{key}", "every value must be positive")
    if limits is not None and not np.all(limits[:, 0] < limits[:, 1]):
        reader.fail("joints.limits_deg", "each pair must be [lower, upper] with lower < upper")
    try:
        robot = robot.with_limits(
            joint=None if limits is None else deg_to_rad(limits),
            velocity=None if velocity is None else deg_to_rad(velocity),
            acceleration=None if acceleration is None else deg_to_rad(acceleration),
        )
    except CellError as error:
        raise CellError(f"key 'joints': {error.message}", file=file, hint=error.hint) from None

    home_deg = reader.get("home", "joints_deg")
    if home_deg is None:
        reader.fail("home.joints_deg", "missing", "give the home position as 6 joint angles in degrees")
    home_q = deg_to_rad(home_deg)
    if not robot.within_limits(home_q):
        reader.fail("home.joints_deg", f"{home_deg.tolist()} deg is outside the joint limits "
                    f"{np.round(robot.joint_limits / DEG, 1).tolist()} deg")

    flavour = reader.get("arc", "flavour", "io")
    if flavour not in ("io", "arcware"):
        reader.fail("arc.flavour", f"{flavour!r} is not one of 'io', 'arcware'")
    arc_defaults = ArcControl()
    arc = ArcControl(**{f.name: reader.get("arc", f.name, getattr(arc_defaults, f.name)) for f in dataclasses.fields(ArcControl)})

    s = PlanSettings()
    g = reader.get
    settings = PlanSettings(
        work_angle_rad=deg_to_rad(g("torch", "work_angle_deg", s.work_angle_rad / DEG)),
        travel_angle_rad=deg_to_rad(g("torch", "travel_angle_deg", s.travel_angle_rad / DEG)),
        turn_rad=deg_to_rad(g("torch", "turn_deg", s.turn_rad / DEG)),
        turn_step_rad=deg_to_rad(g("torch", "turn_step_deg", s.turn_step_rad / DEG)),
        turn_rate_rad_m=deg_to_rad(g("torch", "turn_rate_deg_per_mm", s.turn_rate_rad_m / DEG * MM)) / MM,
        approach_m=mm_to_m(g("torch", "approach_mm", s.approach_m / MM)),
        retract_m=mm_to_m(g("torch", "retract_mm", s.retract_m / MM)),
        generated_speed_m_s=mm_to_m(g("torch", "approach_speed_mm_s", s.generated_speed_m_s / MM)),
        thresholds=MappingProxyType({c.name: c.setting.to_si(g(c.setting.section, c.setting.key, c.setting.default))
                                     for c in CONSTRAINTS if c.setting is not None}),
        joint_move_speed_ratio=float(g("joints", "joint_move_speed_ratio", s.joint_move_speed_ratio)),
        max_step_m=mm_to_m(g("sampling", "max_step_mm", s.max_step_m / MM)),
        max_step_rad=deg_to_rad(g("sampling", "max_step_deg", s.max_step_rad / DEG)),
        ramp_m=mm_to_m(g("sampling", "ramp_mm", s.ramp_m / MM)),
        air_acceleration_m_s2=float(g("sampling", "air_acceleration_m_s2", s.air_acceleration_m_s2)),
        time_step_s=g("sampling", "time_step_ms", s.time_step_s * 1e3) * 1e-3,
        corner_rad=deg_to_rad(g("sampling", "corner_deg", s.corner_rad / DEG)),
        face_tolerance_m=mm_to_m(g("sampling", "face_tolerance_mm", s.face_tolerance_m / MM)),
        allow_restarts=bool(g("weld", "allow_restarts", s.allow_restarts)),
        restart_overlap_m=mm_to_m(g("weld", "restart_overlap_mm", s.restart_overlap_m / MM)),
    )
    collision = CollisionSettings(
        enabled=bool(g("collision", "enabled", True)),
        nozzle_exempt_m=mm_to_m(float(g("collision", "nozzle_exempt_mm", 15.0))),
        detour_height_m=mm_to_m(float(g("collision", "detour_height_mm", 50.0))),
        clearance_plane_m=None if g("collision", "clearance_plane_mm") is None
        else mm_to_m(float(g("collision", "clearance_plane_mm"))),
    )
    seam_defaults = SeamSettings()
    seams = SeamSettings(
        label=g("seams", "default_label"),
        min_angle_rad=deg_to_rad(float(g("seams", "min_angle_deg", seam_defaults.min_angle_rad / DEG))),
        max_angle_rad=deg_to_rad(float(g("seams", "max_angle_deg", seam_defaults.max_angle_rad / DEG))),
        min_length_m=mm_to_m(float(g("seams", "min_length_mm", seam_defaults.min_length_m / MM))),
        split_rad=deg_to_rad(float(g("seams", "corner_deg", seam_defaults.split_rad / DEG))),
        setback_m=mm_to_m(float(g("seams", "corner_setback_mm", seam_defaults.setback_m / MM))),
    )
    if seams.min_angle_rad > seams.max_angle_rad:
        reader.fail("seams.min_angle_deg", f"{seams.min_angle_rad / DEG:g} deg is above max_angle_deg "
                    f"{seams.max_angle_rad / DEG:g} deg")
    if seams.label is not None:
        try:
            parse_label(seams.label)
        except InputError as error:
            reader.fail("seams.default_label", error.message, error.hint)
    torch_bodies = tuple(_torch_body(reader, k, entry) for k, entry in enumerate(reader.entries("torch_body")))
    fixtures = tuple(_fixture(reader, k, entry, wobj, path.parent) for k, entry in enumerate(reader.entries("fixtures")))
    return Cell(
        robot=robot,
        tool=tool,
        wobj=wobj,
        home_q=home_q,
        arc=arc,
        settings=settings,
        user_frame=int(reader.get("wobj", "user_frame", 1)),
        tool_number=int(reader.get("tool", "number", 1)),
        wobj_name=reader.get("wobj", "name", "wobjPart"),
        name=reader.get("", "name", path.stem),
        file=file,
        torch_bodies=torch_bodies,
        fixtures=fixtures,
        collision=collision,
        seams=seams,
        targets=reader.targets(),
    )


def _torch_body(reader: _Reader, k: int, entry: dict) -> TorchBody:
    for key in ("from_mm", "to_mm", "radius_mm"):
        if key not in entry:
            reader.fail(f"torch_body[{k}].{key}", "missing", "a torch body is a capsule: from_mm, to_mm, radius_mm")
    return TorchBody(entry.get("name", f"torch body {k + 1}"), mm_to_m(entry["from_mm"]), mm_to_m(entry["to_mm"]),
                     mm_to_m(float(entry["radius_mm"])))


def _fixture(reader: _Reader, k: int, entry: dict, wobj: np.ndarray, folder: Path) -> Fixture:
    """A [[fixtures]] entry in the robot base frame (given in the work object's frame by default)."""
    name, kind, where = entry.get("name", f"fixture {k + 1}"), entry.get("kind"), f"fixtures[{k}]"
    frame = entry.get("frame", "wobj")
    if frame not in ("wobj", "base"):
        reader.fail(f"{where}.frame", f"{frame!r} is not one of 'wobj', 'base'")
    place = wobj if frame == "wobj" else np.eye(4)
    needs = {"box": ("min_mm", "max_mm"), "cylinder": ("from_mm", "to_mm", "radius_mm"), "mesh": ("file",)}
    if kind not in needs:
        reader.fail(f"{where}.kind", f"{kind!r} is not one of 'box', 'cylinder', 'mesh'")
    for key in needs[kind]:
        if key not in entry:
            reader.fail(f"{where}.{key}", "missing", f"a {kind} fixture needs {', '.join(needs[kind])}")
    extra = set(entry) - set(needs[kind]) - {"name", "kind", "frame"}
    if extra:
        reader.fail(f"{where}.{sorted(extra)[0]}", f"not a key of a {kind} fixture",
                    f"a {kind} fixture has {', '.join(needs[kind])}")
    if kind == "box":
        lo, hi = mm_to_m(entry["min_mm"]), mm_to_m(entry["max_mm"])
        if not np.all(hi > lo):
            reader.fail(f"{where}.max_mm", "every coordinate must be above min_mm")
        pose = place @ _pose((lo + hi) / 2.0, np.eye(3))
        return Fixture(name, "box", pose=pose, size_m=hi - lo)
    if kind == "cylinder":
        a, b = mm_to_m(entry["from_mm"]), mm_to_m(entry["to_mm"])
        length = float(np.linalg.norm(b - a))
        if length <= 0 or entry["radius_mm"] <= 0:
            reader.fail(f"{where}.to_mm", "a cylinder needs a length and a radius above zero")
        from cad2robot.core.spatial import frame_with_z

        pose = place @ _pose((a + b) / 2.0, frame_with_z((b - a) / length))
        return Fixture(name, "cylinder", pose=pose, size_m=np.array([0.0, 0.0, length]),
                       radius_m=mm_to_m(float(entry["radius_mm"])))
    file = Path(entry["file"])
    if not file.is_absolute():
        file = folder / file
    try:
        import trimesh

        mesh = trimesh.load(str(file), force="mesh")
        triangles = np.asarray(mesh.triangles, dtype=float).reshape(-1, 3, 3)
    except Exception as error:  # trimesh raises many kinds: every one is a bad fixture file
        reader.fail(f"{where}.file", f"cannot read the mesh {str(file)!r}: {error}", "give a mesh trimesh reads")
    if len(triangles) == 0:
        reader.fail(f"{where}.file", f"the mesh {str(file)!r} has no faces")
    points = mm_to_m(triangles.reshape(-1, 3)) @ place[:3, :3].T + place[:3, 3]
    return Fixture(name, "mesh", triangles_m=points.reshape(-1, 3, 3))
