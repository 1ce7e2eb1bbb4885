"""The project's one DXF writer (ASCII, AC1015 / R2000 layout): the samples and the tests' drawings.

Deterministic: the same calls give the same bytes. Entities keep the line of their `0` group.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

INSUNITS = {"unitless": 0, "inch": 1, "foot": 2, "mm": 4, "cm": 5, "m": 6}


def _num(value) -> str:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"cannot write {value} to DXF")
    if value == 0.0:
        return "0.0"
    return repr(value)


def arbitrary_axes(normal):
    """OCS x and y axes of an extrusion direction (DXF arbitrary-axis algorithm, 1/64 rule)."""
    n = _unit(normal)
    if abs(n[0]) < 1.0 / 64.0 and abs(n[1]) < 1.0 / 64.0:
        ax = _cross((0.0, 1.0, 0.0), n)
    else:
        ax = _cross((0.0, 0.0, 1.0), n)
    ax = _unit(ax)
    return ax, _cross(n, ax), n


def ocs_to_wcs(point, normal):
    ax, ay, az = arbitrary_axes(normal)
    return tuple(point[0] * ax[k] + point[1] * ay[k] + point[2] * az[k] for k in range(3))


def _unit(v):
    length = math.sqrt(sum(c * c for c in v))
    return tuple(c / length for c in v)


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@dataclass
class _Entity:
    kind: str
    layer: str
    body: list  # (code, value) after the common AcDbEntity part
    tag: str | None = None  # caller's name for it, to find its handle and line afterwards


@dataclass
class _Block:
    name: str
    base: tuple
    entities: list = field(default_factory=list)


class DxfWriter:
    """Collect layers, blocks and entities; `text()` lays out HEADER .. OBJECTS and EOF."""

    def __init__(self, units: str = "mm"):
        self.units = units
        self.layers: dict[str, int] = {"0": 7}
        self.blocks: list[_Block] = []
        self.entities: list[_Entity] = []
        self._target = self.entities
        self.handles: dict[str, str] = {}  # tag -> handle, filled by text()
        self.lines: dict[str, int] = {}  # tag -> 1-based line of the entity's `0` group

    # -- content -------------------------------------------------------------------------
    def layer(self, name: str, color: int = 7) -> str:
        self.layers.setdefault(name, color)
        return name

    def block(self, name: str, base=(0.0, 0.0, 0.0)) -> "DxfWriter":
        """Following entities go into block `name` until `end_block()`."""
        block = _Block(name, tuple(base))
        self.blocks.append(block)
        self._target = block.entities
        return self

    def end_block(self) -> None:
        self._target = self.entities

    def _add(self, kind, layer, body, tag):
        self.layer(layer)
        self._target.append(_Entity(kind, layer, body, tag))

    def line(self, layer, p0, p1, tag=None):
        self._add("LINE", layer, [(100, "AcDbLine"), *_point(10, p0), *_point(11, p1)], tag)

    def face(self, layer, corners, tag=None):
        """3DFACE of 3 or 4 corners in WCS (a triangle repeats its third corner)."""
        corners = list(corners)
        if len(corners) == 3:
            corners.append(corners[2])
        body = [(100, "AcDbFace")]
        for k, corner in enumerate(corners):
            body += _point(10 + k, corner)
        self._add("3DFACE", layer, body, tag)

    def arc(self, layer, center_ocs, radius, start_deg, end_deg, normal=(0.0, 0.0, 1.0), tag=None):
        body = [(100, "AcDbCircle"), *_point(10, center_ocs), (40, radius), *_point(210, normal),
                (100, "AcDbArc"), (50, start_deg), (51, end_deg)]
        self._add("ARC", layer, body, tag)

    def circle(self, layer, center_ocs, radius, normal=(0.0, 0.0, 1.0), tag=None):
        body = [(100, "AcDbCircle"), *_point(10, center_ocs), (40, radius), *_point(210, normal)]
        self._add("CIRCLE", layer, body, tag)

    def lwpolyline(self, layer, points_ocs, *, closed=False, elevation=0.0, normal=(0.0, 0.0, 1.0), bulges=None, tag=None):
        body = [(100, "AcDbPolyline"), (90, len(points_ocs)), (70, 1 if closed else 0), (38, elevation)]
        for k, (x, y) in enumerate(points_ocs):
            body += [(10, x), (20, y)]
            if bulges and bulges[k]:
                body.append((42, bulges[k]))
        body += _point(210, normal)
        self._add("LWPOLYLINE", layer, body, tag)

    def spline(self, layer, degree, control_points, knots, *, weights=None, normal=None, tag=None):
        flags = (8 if normal is not None else 0) | (4 if weights is not None else 0)
        body = [(100, "AcDbSpline")]
        if normal is not None:
            body += _point(210, normal)
        body += [(70, flags), (71, degree), (72, len(knots)), (73, len(control_points)), (74, 0),
                 (42, 1e-10), (43, 1e-10)]
        body += [(40, k) for k in knots]
        if weights is not None:
            body += [(41, w) for w in weights]
        for point in control_points:
            body += _point(10, point)
        self._add("SPLINE", layer, body, tag)

    def insert(self, layer, block, point, *, scale=(1.0, 1.0, 1.0), rotation_deg=0.0, normal=(0.0, 0.0, 1.0), tag=None):
        body = [(100, "AcDbBlockReference"), (2, block), *_point(10, point),
                (41, scale[0]), (42, scale[1]), (43, scale[2]), (50, rotation_deg), *_point(210, normal)]
        self._add("INSERT", layer, body, tag)

    # -- layout --------------------------------------------------------------------------
    def text(self) -> str:
        self.handles, self.lines = {}, {}
        out = _Out()
        body = self._body(out)
        header = [(0, "SECTION"), (2, "HEADER"),
                  (9, "$ACADVER"), (1, "AC1015"),
                  (9, "$DWGCODEPAGE"), (3, "ANSI_1252"),
                  (9, "$INSBASE"), *_point(10, (0.0, 0.0, 0.0)),
                  (9, "$INSUNITS"), (70, INSUNITS[self.units]),
                  (9, "$HANDSEED"), (5, format(out.next_handle, "X")),
                  (0, "ENDSEC")]
        header_lines = 2 * len(header)
        for tag in self.lines:
            self.lines[tag] += header_lines
        return _format(header) + body

    def write(self, path) -> None:
        with open(path, "w", encoding="cp1252", newline="\n") as handle:
            handle.write(self.text())

    def _body(self, out: "_Out") -> str:
        g = out.groups
        g += [(0, "SECTION"), (2, "CLASSES"), (0, "ENDSEC")]
        g += [(0, "SECTION"), (2, "TABLES")]

        def table(name, records):
            handle = out.handle()
            g.extend([(0, "TABLE"), (2, name), (5, handle), (330, "0"), (100, "AcDbSymbolTable"), (70, len(records))])
            for record in records:
                record(handle)
            g.append((0, "ENDTAB"))

        def ltype(name, description):
            def record(owner):
                g.extend([(0, "LTYPE"), (5, out.handle()), (330, owner), (100, "AcDbSymbolTableRecord"),
                          (100, "AcDbLinetypeTableRecord"), (2, name), (70, 0), (3, description),
                          (72, 65), (73, 0), (40, 0.0)])
            return record

        def layer(name, color):
            def record(owner):
                g.extend([(0, "LAYER"), (5, out.handle()), (330, owner), (100, "AcDbSymbolTableRecord"),
                          (100, "AcDbLayerTableRecord"), (2, name), (70, 0), (62, color), (6, "Continuous")])
            return record

        def simple(kind, subclass, name, extra=()):
            def record(owner):
                g.extend([(0, kind), (5, out.handle()), (330, owner), (100, "AcDbSymbolTableRecord"),
                          (100, subclass), (2, name), (70, 0), *extra])
            return record

        block_records: dict[str, str] = {}

        def block_record(name):
            def record(owner):
                block_records[name] = out.handle()
                g.extend([(0, "BLOCK_RECORD"), (5, block_records[name]), (330, owner),
                          (100, "AcDbSymbolTableRecord"), (100, "AcDbBlockTableRecord"), (2, name)])
            return record

        table("VPORT", [])
        table("LTYPE", [ltype("ByBlock", ""), ltype("ByLayer", ""), ltype("Continuous", "Solid line")])
        table("LAYER", [layer(name, color) for name, color in self.layers.items()])
        table("STYLE", [simple("STYLE", "AcDbTextStyleTableRecord", "Standard",
                               [(40, 0.0), (41, 1.0), (50, 0.0), (71, 0), (42, 2.5), (3, "txt"), (4, "")])])
        table("VIEW", [])
        table("UCS", [])
        table("APPID", [simple("APPID", "AcDbRegAppTableRecord", "ACAD")])
        table("DIMSTYLE", [])
        names = ["*Model_Space", "*Paper_Space"] + [b.name for b in self.blocks]
        table("BLOCK_RECORD", [block_record(name) for name in names])
        g.append((0, "ENDSEC"))

        g += [(0, "SECTION"), (2, "BLOCKS")]
        for block in [_Block("*Model_Space", (0.0, 0.0, 0.0)), _Block("*Paper_Space", (0.0, 0.0, 0.0))] + self.blocks:
            owner = block_records[block.name]
            g.extend([(0, "BLOCK"), (5, out.handle()), (330, owner), (100, "AcDbEntity"), (8, "0"),
                      (100, "AcDbBlockBegin"), (2, block.name), (70, 0), *_point(10, block.base),
                      (3, block.name), (1, "")])
            for entity in block.entities:
                self._entity(out, entity, owner)
            g.extend([(0, "ENDBLK"), (5, out.handle()), (330, owner), (100, "AcDbEntity"), (8, "0"),
                      (100, "AcDbBlockEnd")])
        g.append((0, "ENDSEC"))

        g += [(0, "SECTION"), (2, "ENTITIES")]
        for entity in self.entities:
            self._entity(out, entity, block_records["*Model_Space"])
        g.append((0, "ENDSEC"))

        root, groups = out.handle(), out.handle()
        g += [(0, "SECTION"), (2, "OBJECTS"),
              (0, "DICTIONARY"), (5, root), (330, "0"), (100, "AcDbDictionary"), (281, 1),
              (3, "ACAD_GROUP"), (350, groups),
              (0, "DICTIONARY"), (5, groups), (330, root), (100, "AcDbDictionary"), (281, 1),
              (0, "ENDSEC"), (0, "EOF")]
        return _format(g)

    def _entity(self, out: "_Out", entity: _Entity, owner: str) -> None:
        handle = out.handle()
        if entity.tag is not None:
            if entity.tag in self.handles:
                raise ValueError(f"tag {entity.tag!r} used twice")
            self.handles[entity.tag] = handle
            self.lines[entity.tag] = 2 * len(out.groups) + 1
        out.groups.extend([(0, entity.kind), (5, handle), (330, owner), (100, "AcDbEntity"), (8, entity.layer)])
        out.groups.extend(entity.body)


class _Out:
    def __init__(self):
        self.groups: list = []
        self.next_handle = 0x10

    def handle(self) -> str:
        value = format(self.next_handle, "X")
        self.next_handle += 1
        return value


def _point(code, point):
    return [(code, point[0]), (code + 10, point[1]), (code + 20, point[2])]


def _value(code: int, value) -> str:
    if isinstance(value, str):
        return value
    # group codes 10-59, 110-149, 210-239, 1010-1059 are reals in DXF
    real = 10 <= code <= 59 or 110 <= code <= 149 or 210 <= code <= 239 or 1010 <= code <= 1059
    return _num(value) if real else str(int(value))


def _format(groups) -> str:
    # AutoCAD right-aligns group codes in three columns
    return "".join(f"{code:>3}\n{_value(code, value)}\n" for code, value in groups)
