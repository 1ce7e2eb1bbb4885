"""Sections, blocks and INSERT expansion: pairs -> `importers.drawing.Drawing` in WCS mm.

Entity geometry comes from `entities`; the pair lists from `tags`.
"""

from __future__ import annotations

import gc
import math
from pathlib import Path

import numpy as np

from ..drawing import Drawing, DrawingCurve
from ..errors import InputError
from cad2robot.core.errors import WarningCode, WarningRecord
from ..ir import Source
from ..limits import DEFAULT_LIMITS, ReaderLimits, raise_hint
from ..options import DEFAULT_READER_OPTIONS, MM_PER_UNIT, ReaderOptions
from . import entities as ent
from .batch import PAPER, batch_entities
from .bulk import Group, one_by_one
from .scan import key_text
from .tags import Tags, decode_escapes, load_tags, units_of

_PATH_KINDS = ("LINE", "ARC", "CIRCLE", "ELLIPSE", "LWPOLYLINE", "POLYLINE", "SPLINE", "HELIX")
_new = object.__new__


class _Curve(DrawingCurve):
    """A DrawingCurve whose primitive, flattening and source are built on first use.

    The parsers validate every number while reading, so building cannot fail later; reading
    a 50 MB drawing stays close to the cost of splitting it into lines. The first primitive
    or flattening asked of a curve builds those of its whole group (`bulk.Group`: the curves
    of one placement) in bulk; a curve the group leaves unset is built here, one by one.
    """

    @property
    def kind(self):
        return self.__dict__["_proto"][0]  # not a key of its own: four keys, and the two built ones, fit a small dict

    @property
    def primitive(self):
        d = self.__dict__
        value = d.get("_primitive")
        if value is None:
            group = d["_group"]
            if not group.built:
                group.build()
                value = d.get("_primitive")
            if value is None:
                value = d["_primitive"] = one_by_one(self)
        return value

    @primitive.setter
    def primitive(self, value):
        self.__dict__["_group"].build()  # or the group's build would replace it
        self.__dict__["_primitive"] = value

    @property
    def points_mm(self):
        d = self.__dict__
        value = d.get("_points")
        if value is None:
            group = d["_group"]
            if not group.built:
                group.build()
                value = d.get("_points")
            if value is None:
                value = self.primitive.flatten(group.tol)
                value.setflags(write=False)
                d["_points"] = value
        return value

    @points_mm.setter
    def points_mm(self, value):
        self.__dict__["_group"].build()
        self.__dict__["_points"] = value

    @property
    def source(self):
        d = self.__dict__
        value = d.get("_source")
        if value is None:
            kind, _, handle, pair = d["_proto"][:4]
            file, path = d["_group"].where
            if handle.__class__ is int:  # the bytes of a short handle (`scan.short_keys`)
                handle = key_text(handle)
            value = d["_source"] = Source(file, d["layer"], kind, (handle.strip() or None) if handle else None,
                                              2 * pair + 1, path)
        return value

    @source.setter
    def source(self, value):
        self.__dict__["_source"] = value

    def __repr__(self):
        return f"DrawingCurve(layer={self.layer!r}, kind={self.kind!r}, primitive={self.primitive!r})"


class _Block:
    __slots__ = ("name", "base", "k0", "k1", "line", "protos", "xref")

    def __init__(self, name, base, k0, k1, line, xref):
        self.name, self.base, self.k0, self.k1, self.line, self.xref = name, base, k0, k1, line, xref
        self.protos = None


class _Reader:
    def __init__(self, tags: Tags, file: str, chord_tol: float, scale: float, limits: ReaderLimits = DEFAULT_LIMITS):
        self.tags = tags
        self.limits = limits
        self.codes = tags.codes
        self.values = tags.values
        self.names = tags.names
        self.zeros = tags.zeros + [len(tags.codes)]
        self.zero_array = np.append(tags.zero_array, len(tags.codes))
        self.file = file
        self.tol = chord_tol
        self.scale = scale
        self.layer_names: dict[str, str] = {}
        self.curves: list = []
        self.faces: list = []
        self.face_layers: list = []
        self.points: list = []
        self.skipped: dict[str, int] = {}
        self.warnings: list[str] = list(tags.warnings)
        self.blocks: dict[str, _Block] = {}
        self.layers: list[str] = []
        self.paper_space = 0
        self.base_matrix = np.diag([scale, scale, scale, 1.0])

    # -- helpers --------------------------------------------------------------------------
    def error(self, message, pair=None, hint=None, layer=None):
        line = None if pair is None else 2 * pair + 1
        return InputError(message, file=self.file, line=line, layer=layer, hint=hint)

    def warn(self, text: str, pair=None, layer=None) -> None:
        self.warnings.append(WarningRecord(text, self.file, None if pair is None else 2 * pair + 1, layer, "dxf"))

    def layer(self, raw: str) -> str:
        name = self.layer_names.get(raw)
        if name is None:
            name = self.layer_names[raw] = decode_escapes(raw)
        return name

    def kind_at(self, k: int) -> str:
        return self.names[k].strip()

    def entity_dict(self, s: int, e: int) -> dict:
        return dict(zip(self.codes[s + 1:e], self.values[s + 1:e]))

    def bad_value(self, s: int, e: int, kind: str, error: Exception):
        """Turn a ValueError from a parser into an InputError naming the offending pair."""
        for j in range(s + 1, e):
            c = self.codes[j]
            numeric = 10 <= c <= 59 or 60 <= c <= 99 or 110 <= c <= 149 or 160 <= c <= 179 or 210 <= c <= 239 \
                or 270 <= c <= 289 or 370 <= c <= 389 or 400 <= c <= 409 or 420 <= c <= 429 or 440 <= c <= 459 \
                or 1010 <= c <= 1071
            if not numeric:
                continue
            text = self.values[j]
            try:
                ent.number(text)
            except ValueError:
                hint = "the file uses a decimal comma: export it with a decimal point" if "," in text \
                    else "the file is damaged: export it again"
                return InputError(f"{kind}: group {c} value {text.strip()[:40]!r} is not a number",
                                  file=self.file, line=2 * j + 2, hint=hint)
            if 60 <= c <= 99 or 270 <= c <= 289:
                try:
                    ent.integer(text)
                except ValueError:
                    try:
                        if not ent.number(text).is_integer():
                            raise ValueError
                    except ValueError:
                        return InputError(f"{kind}: group {c} value {text.strip()[:40]!r} is not an integer",
                                          file=self.file, line=2 * j + 2, hint="the file is damaged: export it again")
        return InputError(f"{kind}: {error}", file=self.file, line=2 * s + 1, hint="the file is damaged: export it again")

    # -- sections -------------------------------------------------------------------------
    def run(self):
        zeros, values, codes, names = self.zeros, self.values, self.codes, self.names
        n = len(zeros) - 1
        k = 0
        entity_ranges = []
        while k < n:
            i = zeros[k]
            kind = names[k].strip()
            if kind == "EOF":
                break
            if kind != "SECTION":
                raise self.error(f"expected 0/SECTION but found 0/{kind[:40]}", i,
                                 hint="the file is damaged or truncated: export it again")
            name = values[i + 1].strip() if i + 1 < len(codes) and codes[i + 1] == 2 else ""
            end = k + 1
            while end < n and names[end].strip() not in ("ENDSEC", "EOF", "SECTION"):
                end += 1
            if end >= n or names[end].strip() != "ENDSEC":
                raise self.error(f"the {name or 'unnamed'} section has no ENDSEC: the file is truncated or damaged",
                                 i, hint="export the drawing as DXF again")
            if name == "TABLES":
                self.read_tables(k + 1, end)
            elif name == "BLOCKS":
                self.read_blocks(k + 1, end)
            elif name == "ENTITIES":
                entity_ranges.append((k + 1, end))
            k = end + 1
        if not entity_ranges:
            raise InputError("the file has no ENTITIES section", file=self.file,
                             hint="is this a DXF drawing? export it again as DXF")
        # blocks may follow ENTITIES in hand-made files, so entities are read last.
        # DIMENSION entities (skipped) are what normally reference the anonymous *D blocks;
        # an explicit INSERT of one (R12 exploded dimensions) is expanded like any block.
        out = []
        for k0, k1 in entity_ranges:
            self.read_entities(k0, k1, out, model_space=True)
        self.check_expansion(out)
        self.emit_all(out, self.base_matrix, None, ())
        if self.paper_space:
            self.warn(f"{self.paper_space} paper-space entities left out")

    def read_tables(self, k0, k1):
        values, zeros, codes, names = self.values, self.zeros, self.codes, self.names
        in_layer_table = False
        for k in range(k0, k1):
            i = zeros[k]
            kind = names[k].strip()
            if kind == "TABLE":
                j = i + 1
                in_layer_table = j < len(codes) and codes[j] == 2 and values[j].strip() == "LAYER"
            elif kind == "ENDTAB":
                in_layer_table = False
            elif kind == "LAYER" and in_layer_table:
                d = self.entity_dict(i, zeros[k + 1])
                if 2 in d:
                    self.layers.append(self.layer(d[2]))

    def read_blocks(self, k0, k1):
        zeros, names = self.zeros, self.names
        k = k0
        while k < k1:
            i = zeros[k]
            kind = names[k].strip()
            if kind != "BLOCK":
                k += 1
                continue
            d = self.entity_dict(i, zeros[k + 1])
            try:
                base = (ent.number(d.get(10, 0)), ent.number(d.get(20, 0)), ent.number(d.get(30, 0)))
                flags = ent.integer(d.get(70, 0))
            except ValueError as error:
                raise self.bad_value(i, zeros[k + 1], "BLOCK", error) from None
            if not ent._finite(*base):
                bad = ent.out_of_range("base point coordinate", base, (10, 20, 30))
                raise self.error(f"BLOCK: {bad}", i, hint=bad.hint)
            name = decode_escapes(d.get(2, d.get(3, "")))
            end = k + 1
            while end < k1 and names[end].strip() not in ("ENDBLK", "BLOCK"):
                end += 1
            if end >= k1 or names[end].strip() != "ENDBLK":
                raise self.error(f"block {name!r} has no ENDBLK", i, hint="the file is damaged: export it again")
            if name in self.blocks:
                self.warn(f"block {name!r} is defined twice; the last definition is used", i)
            self.blocks[name] = _Block(name, base, k + 1, end, 2 * i + 1, bool(flags & 4))
            k = end + 1

    # -- entities -------------------------------------------------------------------------
    def read_entities(self, k0, k1, out, model_space):
        """Parse entities zeros[k0:k1] into protos appended to `out`.

        Proto: (kind, raw layer, handle, pair, maker, data) for curves; ("FACE", layer, ...,
        triangles); ("POINT", ...); ("INSERT", layer, handle, pair, None, insert data).
        """
        codes, values, zeros, names = self.codes, self.values, self.zeros, self.names
        skipped = self.skipped
        fast = None
        if model_space and k1 - k0 > 64:
            try:
                fast = batch_entities(self.tags, self.tags.code_array, self.zero_array, k0, k1)
            except ValueError:
                fast = None  # some value is not a number: the per-entity pass says where
        k = k0
        if fast is not None and None not in fast and PAPER not in fast:
            out.extend(fast)  # the batch pass took every entity
            k = k1
        while k < k1:
            if fast is not None:
                proto = fast[k - k0]
                if proto is not None:
                    if proto is PAPER:
                        self.paper_space += 1
                    else:
                        out.append(proto)
                    k += 1
                    continue
            s = zeros[k]
            e = zeros[k + 1]
            kind = names[k]
            if kind not in _PARSERS:
                kind = kind.strip()
            k += 1
            if kind in _SIMPLE:
                d = dict(zip(codes[s + 1:e], values[s + 1:e]))
                if model_space and d.get(67, "0").strip() == "1":
                    self.paper_space += 1
                    continue
                try:
                    out.append(_SIMPLE[kind](self, d, s, kind))
                except ValueError as error:
                    raise self.bad_value(s, e, kind, error) from None
                except ent.EntityError as error:
                    raise self.error(f"{kind}: {error}", s, hint=error.hint, layer=self.layer(d.get(8, "0"))) from None
                continue
            if kind in ("LWPOLYLINE", "SPLINE", "HELIX"):
                layer, handle, paper = self.common(s, e)
                if model_space and paper:
                    self.paper_space += 1
                    continue
                try:
                    if kind == "LWPOLYLINE":
                        out.append((kind, layer, handle, s, ent.make_path, ent.parse_lwpolyline(codes[s + 1:e], values[s + 1:e])))
                    else:
                        out.append((kind, layer, handle, s, ent.make_spline, ent.parse_spline(codes[s + 1:e], values[s + 1:e])))
                except ValueError as error:
                    raise self.bad_value(s, e, kind, error) from None
                except ent.EntityError as error:
                    raise self.error(f"{kind}: {error}", s, hint=error.hint, layer=self.layer(layer)) from None
                continue
            if kind == "POLYLINE":
                k_end = k
                while k_end < k1 and names[k_end].strip() == "VERTEX":
                    k_end += 1
                if k_end >= k1 or names[k_end].strip() != "SEQEND":
                    raise self.error("POLYLINE has no SEQEND after its vertices", s,
                                     hint="the file is damaged or truncated: export it again")
                layer, handle, paper = self.common(s, e)
                vertex_ranges = [(zeros[j], zeros[j + 1]) for j in range(k, k_end)]
                k = k_end + 1
                if model_space and paper:
                    self.paper_space += 1
                    continue
                self.read_polyline(s, e, layer, handle, vertex_ranges, out)
                continue
            if kind == "INSERT" or kind == "MINSERT":
                d = dict(zip(codes[s + 1:e], values[s + 1:e]))
                # ATTRIB records and their SEQEND belong to the INSERT
                if k < k1 and names[k].strip() == "ATTRIB":
                    while k < k1 and names[k].strip() == "ATTRIB":
                        skipped["ATTRIB"] = skipped.get("ATTRIB", 0) + 1
                        k += 1
                    if k < k1 and names[k].strip() == "SEQEND":
                        k += 1
                elif d.get(66, "0").strip() == "1" and k < k1 and names[k].strip() == "SEQEND":
                    k += 1
                if model_space and d.get(67, "0").strip() == "1":
                    self.paper_space += 1
                    continue
                try:
                    out.append(self.parse_insert(d, s))
                except ValueError as error:
                    raise self.bad_value(s, e, kind, error) from None
                except ent.EntityError as error:
                    raise self.error(f"{kind}: {error}", s, hint=error.hint) from None
                continue
            if kind in ("SEQEND", "ENDBLK"):
                continue
            if model_space:
                d67 = self.common(s, e)[2]
                if d67:
                    self.paper_space += 1
                    continue
            skipped[kind] = skipped.get(kind, 0) + 1

    def common(self, s, e):
        """(raw layer, raw handle, in paper space) of the entity at pair s, without a dict.

        Scans the whole entity (a writer may put the subclass markers first); the last
        occurrence wins, as in the dict-based parsers; XDATA (1000+) ends the scan."""
        layer, handle, paper = "0", None, False
        for c, v in zip(self.codes[s + 1:e], self.values[s + 1:e]):
            if c == 8:
                layer = v
            elif c == 5:
                handle = v.strip() or None
            elif c == 67:
                paper = v.strip() == "1"
            elif c >= 1000:
                break
        return layer, handle, paper

    def read_polyline(self, s, e, layer, handle, vertex_ranges, out):
        codes, values = self.codes, self.values
        d = dict(zip(codes[s + 1:e], values[s + 1:e]))
        try:
            flags = ent.integer(d.get(70, "0"))
            elevation = ent.number(d.get(30, "0"))
            ocs = ent._extrusion(d)
            verts = []
            for vs, ve in vertex_ranges:
                vd = dict(zip(codes[vs + 1:ve], values[vs + 1:ve]))
                verts.append((ent.number(vd.get(10, "0")), ent.number(vd.get(20, "0")), ent.number(vd.get(30, "0")),
                              ent.number(vd.get(42, "0")), ent.integer(vd.get(70, "0")),
                              tuple(ent.integer(vd.get(c, "0")) for c in (71, 72, 73, 74)), vs))
            m_count, n_count = ent.integer(d.get(71, "0")), ent.integer(d.get(72, "0"))
        except ValueError as error:
            bad = self.bad_value(s, e, "POLYLINE", error)
            for vs, ve in vertex_ranges:
                if bad.line == 2 * s + 1:
                    bad = self.bad_value(vs, ve, "VERTEX", error)
            raise bad from None
        except ent.EntityError as error:
            raise self.error(f"POLYLINE: {error}", s, layer=self.layer(layer)) from None
        if not ent._finite(*(x for v in verts for x in v[:4]), elevation):
            bad = ent.out_of_range("vertex coordinate or elevation", [x for v in verts for x in v[:4]] + [elevation])
            raise self.error(f"POLYLINE: {bad}", s, hint=bad.hint, layer=self.layer(layer))
        if flags & 64:  # polyface mesh: location vertices, then face records
            locations = [v for v in verts if v[4] & 64]
            triangles = []
            for v in verts:
                if v[4] & 128 and not v[4] & 64:
                    idx = [abs(i) for i in v[5] if i != 0]
                    if any(i > len(locations) for i in idx):
                        raise self.error(f"polyface face refers to vertex {max(idx)} of {len(locations)}", v[6])
                    corners = [locations[i - 1][:3] for i in idx]
                    if len(corners) >= 3:
                        triangles.append(corners[:3])
                        if len(corners) == 4 and corners[3] != corners[2]:
                            triangles.append([corners[0], corners[2], corners[3]])
            out.append(("FACE", layer, handle, s, None, np.array(triangles, dtype=float).reshape(-1, 3, 3)))
            return
        if flags & 16:  # polygon mesh of m x n vertices
            grid = [v[:3] for v in verts]
            if m_count < 1 or n_count < 1 or len(grid) != m_count * n_count:
                self.warn(f"polygon mesh with {len(grid)} vertices for {m_count} x {n_count} left out", s,
                          self.layer(layer))
                self.skipped["POLYLINE (mesh)"] = self.skipped.get("POLYLINE (mesh)", 0) + 1
                return
            g = np.array(grid, dtype=float).reshape(m_count, n_count, 3)
            rows = m_count if flags & 1 else m_count - 1
            cols = n_count if flags & 32 else n_count - 1
            triangles = []
            for a in range(rows):
                for b in range(cols):
                    p00, p01 = g[a, b], g[a, (b + 1) % n_count]
                    p10, p11 = g[(a + 1) % m_count, b], g[(a + 1) % m_count, (b + 1) % n_count]
                    triangles += [[p00, p01, p11], [p00, p11, p10]]
            out.append(("FACE", layer, handle, s, None, np.array(triangles, dtype=float).reshape(-1, 3, 3)))
            return
        if flags & 4:  # spline-fit: keep the fitted vertices, drop the frame (flag 16)
            verts = [v for v in verts if not v[4] & 16]
        if not verts:
            self.warn("POLYLINE without vertices left out", s, self.layer(layer))
            return
        closed = bool(flags & 1)
        if flags & 8:  # 3D polyline: WCS vertices, straight pieces
            pts = [v[:3] for v in verts]
            n_edges = len(pts) if closed else len(pts) - 1
            pieces = [("L", pts[i], pts[(i + 1) % len(pts)]) for i in range(n_edges)
                      if pts[i] != pts[(i + 1) % len(pts)]]
            if not pieces:
                pieces = [("L", pts[0], pts[0])]
        else:
            pieces = ent.bulge_pieces([(v[0], v[1], elevation) for v in verts], [v[3] for v in verts], closed, ocs)
        out.append(("POLYLINE", layer, handle, s, ent.make_path, pieces))

    def parse_insert(self, d, s):
        name = decode_escapes(d.get(2, ""))
        ins = np.array([ent.number(d.get(10, 0)), ent.number(d.get(20, 0)), ent.number(d.get(30, 0))])
        sx, sy, sz = ent.number(d.get(41, 1)), ent.number(d.get(42, 1)), ent.number(d.get(43, 1))
        rotation = ent.number(d.get(50, 0)) * math.pi / 180.0
        cols, rows = ent.integer(d.get(70, 1)), ent.integer(d.get(71, 1))
        dx, dy = ent.number(d.get(44, 0)), ent.number(d.get(45, 0))
        ocs = ent._extrusion(d)
        if not ent._finite(*ins, sx, sy, sz, rotation, dx, dy):
            raise ent.out_of_range("value", (*ins, sx, sy, sz, rotation, dx, dy), (10, 20, 30, 41, 42, 43, 50, 44, 45))
        if max(abs(sx), abs(sy), abs(sz)) > 1e6:
            raise ent.EntityError(f"INSERT scale ({sx}, {sy}, {sz}) is beyond 1e6", hint="check the block scale")
        return ("INSERT", d.get(8, "0"), (d.get(5) or "").strip() or None, s, None,
                (name, ins, (sx, sy, sz), rotation, max(cols, 1), max(rows, 1), dx, dy, ocs))

    def block_protos(self, block: _Block):
        if block.protos is None:
            block.protos = []
            self.read_entities(block.k0, block.k1, block.protos, model_space=False)
        return block.protos

    def find_block(self, name):
        block = self.blocks.get(name)
        if block is None:
            folded = name.casefold()
            for key, value in self.blocks.items():
                if key.casefold() == folded:
                    return value
        return block

    def placed_block(self, data):
        """The block an INSERT places, or None when it places nothing (undefined, external, zero scale)."""
        block = self.find_block(data[0])
        if block is None or block.xref or min(abs(v) for v in data[2]) < 1e-300:
            return None
        return block

    def check_expansion(self, top) -> None:
        """Count what the INSERTs of `top` expand to on the block graph, before placing anything:
        entities, placements and nesting depth (each block's totals once, memoised), so a cyclic or
        exponential block tree is refused in time linear in the file, at the INSERT that exceeds."""
        limits = self.limits
        totals: dict[int, tuple[int, int, int]] = {}  # id(block) -> (entities, placements, depth)
        open_blocks: list[str] = []

        def count(protos, chain) -> tuple[int, int, int]:
            entities = placements = depth = 0
            for proto in protos:
                if proto[0] != "INSERT":
                    entities += 1
                    continue
                data, s = proto[5], proto[3]
                block = self.placed_block(data)
                if block is None:
                    continue
                if block.name in open_blocks:
                    cycle = " -> ".join(open_blocks[open_blocks.index(block.name):] + [block.name])
                    raise self.error(f"block {block.name!r} inserts itself ({cycle})", s,
                                     hint="break the cycle of block references in the drawing")
                if len(chain) >= limits.max_block_depth:
                    raise self.error(f"blocks are nested deeper than {limits.max_block_depth} levels "
                                     f"({' -> '.join(chain + (block.name,))})", s,
                                     hint=raise_hint("max_block_depth", limits) + ", or explode some blocks")
                inner = totals.get(id(block))
                if inner is None:
                    open_blocks.append(block.name)
                    inner = totals[id(block)] = count(self.block_protos(block), chain + (block.name,))
                    open_blocks.pop()
                copies = data[4] * data[5]
                entities += copies * inner[0]
                placements += copies * (1 + inner[1])
                depth = max(depth, 1 + inner[2])
                inside = f" in block {' -> '.join(reversed(chain))}" if chain else ""
                if placements > limits.max_inserts:
                    raise self.error(f"the INSERTs of block {block.name!r}{inside} make more than {limits.max_inserts} "
                                     "block placements (nested blocks multiply)", s,
                                     hint=raise_hint("max_inserts", limits) + ", or explode the nested blocks")
                if entities > limits.max_entities:
                    raise self.error(f"the INSERTs of block {block.name!r}{inside} expand to more than "
                                     f"{limits.max_entities} entities", s,
                                     hint=raise_hint("max_entities", limits) + ", or explode the nested blocks")
            return entities, placements, depth

        try:
            entities, _, _ = count(top, ())
        finally:
            count = None  # the recursive closure refers to itself: no cycle may keep the reader alive
        if entities > limits.max_entities:
            raise self.error(f"the drawing has more than {limits.max_entities} entities",
                             top[min(limits.max_entities, len(top) - 1)][3],
                             hint=raise_hint("max_entities", limits))

    # -- placing --------------------------------------------------------------------------
    def emit_all(self, protos, matrix, parent_layer, path):
        """Turn protos into curves / faces / points placed by `matrix` (4x4, includes mm)."""
        curves = self.curves
        identity = matrix is self.base_matrix
        # shared by every curve placed here: how to build the primitive and the Source
        group = Group((None if identity else matrix, self.scale), self.tol, (self.file, path))
        group_append = group.curves.append
        layer_names = self.layer_names
        layer_of = self.layer
        new = _new
        cls = _Curve
        append = curves.append
        for proto in protos:
            kind, raw_layer, handle, s, maker, data = proto
            if parent_layer is not None and raw_layer == "0":
                layer = parent_layer
            else:
                layer = layer_names.get(raw_layer) or layer_of(raw_layer)
            if maker is not None:
                c = new(cls)
                cd = c.__dict__
                cd["layer"] = layer
                cd["_proto"] = proto
                cd["_group"] = group
                append(c)
                group_append(c)
            elif kind == "INSERT":
                self.expand(data, matrix, layer, path, s)
            elif kind == "FACE":
                if len(data):
                    tri = data.reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3]
                    self.faces.append(tri.reshape(-1, 3, 3))
                    self.face_layers.extend([layer] * len(data))
            elif kind == "POINT":
                self.points.append((layer, np.asarray(data) @ matrix[:3, :3].T + matrix[:3, 3]))

    def expand(self, data, matrix, layer, path, s):
        name, ins, scales, rotation, cols, rows, dx, dy, ocs = data
        if name in path:
            chain = " -> ".join(path + (name,))
            raise self.error(f"block {name!r} inserts itself ({chain})", s,
                             hint="break the cycle of block references in the drawing")
        block = self.find_block(name)
        if block is None:
            self.warn(f"INSERT of undefined block {name!r} left out", s, layer)
            self.skipped["INSERT"] = self.skipped.get("INSERT", 0) + 1
            return
        if block.xref:
            self.warn(f"external reference {name!r} cannot be read, left out", s, layer)
            self.skipped["INSERT"] = self.skipped.get("INSERT", 0) + 1
            return
        sx, sy, sz = scales
        if abs(sx) < 1e-300 or abs(sy) < 1e-300 or abs(sz) < 1e-300:
            self.warn(f"INSERT of {name!r} with a zero scale left out", s, layer)
            return
        protos = self.block_protos(block)  # counted by check_expansion before any placing
        c, sn = math.cos(rotation), math.sin(rotation)
        rot = np.array([[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]])
        a = np.eye(3) if ocs is None else ocs
        linear = a @ rot @ np.diag([sx, sy, sz])
        base = np.array(block.base)
        for row in range(rows):
            for col in range(cols):
                # MINSERT spacing runs along the rotated block axes, in the OCS
                offset = ins + rot @ np.array([col * dx, row * dy, 0.0])
                local = np.eye(4)
                local[:3, :3] = linear
                local[:3, 3] = a @ offset - linear @ base
                placed = matrix @ local
                if not np.all(np.abs(placed) < 1e30):
                    raise self.error(f"nested INSERTs of {name!r} place geometry beyond any drawing size", s,
                                     hint="check the block scales")
                self.emit_all(protos, placed, layer, path + (name,))


# ---- simple entities: parsed from a dict of their pairs --------------------------------------

def _simple_line(reader, d, s, kind):
    return (kind, d.get(8, "0"), _handle(d), s, ent.make_line, ent.parse_line(d))


def _simple_arc(reader, d, s, kind):
    return (kind, d.get(8, "0"), _handle(d), s, ent.make_arc, ent.parse_arc(d, kind == "CIRCLE"))


def _simple_ellipse(reader, d, s, kind):
    return (kind, d.get(8, "0"), _handle(d), s, ent.make_ellipse, ent.parse_ellipse(d))


def _simple_point(reader, d, s, kind):
    p = np.array([ent.number(d.get(10, 0)), ent.number(d.get(20, 0)), ent.number(d.get(30, 0))])
    if not ent._finite(*p):
        raise ent.out_of_range("coordinate", p, (10, 20, 30))
    return ("POINT", d.get(8, "0"), _handle(d), s, None, p)


def _simple_face(reader, d, s, kind):
    return ("FACE", d.get(8, "0"), _handle(d), s, None, ent.parse_3dface(d))


def _handle(d):
    h = d.get(5)
    if h is None:
        return None
    return h.strip() or None


_SIMPLE = {
    "LINE": _simple_line,
    "ARC": _simple_arc,
    "CIRCLE": _simple_arc,
    "ELLIPSE": _simple_ellipse,
    "POINT": _simple_point,
    "3DFACE": _simple_face,
}
_PARSERS = set(_SIMPLE) | {"LWPOLYLINE", "SPLINE", "HELIX", "POLYLINE", "INSERT", "VERTEX", "SEQEND"}

SUFFIXES = (".dxf",)


def read_dxf(path, options: ReaderOptions = DEFAULT_READER_OPTIONS) -> Drawing:
    """Read an ASCII DXF file (R12 ... R2018) into a `Drawing` in WCS millimetres.

    Of the options it reads the chord tolerance, `units` (overrides `$INSUNITS`, with a warning
    when they disagree) and the limits. Raises `InputError` (with file and line) for anything that
    cannot be read as given, or that exceeds the limits (entities after block expansion, nesting
    depth, block placements), and for `seams`, which only a mesh has.
    """
    file = str(path)
    if options.seams is not None:
        raise InputError("--detect-seams applies to mesh files, not .dxf drawings", file=file,
                         hint="a DXF draws its seams on WELD layers")
    chord_tol_mm, limits = options.chord_tol_mm, options.limits
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise InputError(f"cannot read the file: {error.strerror or error}", file=file) from None
    # The reader allocates one small object per entity and none of them form cycles: the
    # cyclic garbage collector would only re-scan them over and over (a third of the time).
    collecting = gc.isenabled()
    gc.disable()
    try:
        tags = load_tags(data, file)
        del data
        units, scale, warning = _drawing_units(tags, file, options.units)
        reader = _Reader(tags, file, float(chord_tol_mm), scale, limits)
        if warning is not None:
            reader.warnings.append(warning)
        reader.run()
    except RecursionError:
        raise InputError("blocks nested too deeply to read", file=file, hint="explode some blocks") from None
    finally:
        if collecting:
            gc.enable()
    faces = np.concatenate(reader.faces) if reader.faces else np.zeros((0, 3, 3))
    return Drawing(
        file=file,
        curves=tuple(reader.curves),
        faces=faces,
        face_layers=tuple(reader.face_layers),
        points=tuple(reader.points),
        units=units,
        scale_to_mm=scale,
        version=tags.acadver,
        encoding=tags.encoding,
        layers=tuple(reader.layers),
        skipped=dict(reader.skipped),
        warnings=tuple(reader.warnings),
        chord_tol_mm=float(chord_tol_mm),
    )


def _drawing_units(tags: Tags, file: str, stated: str | None) -> tuple[str, float, WarningRecord | None]:
    """(unit name, mm per drawing unit, warning or None): `$INSUNITS`, or the `--units` stated for it."""
    if stated is None:
        units, scale, warning = units_of(tags, file)
        return units, scale, None if warning is None else WarningRecord(warning, file, tags.insunits_line, None, "dxf",
                                                                        WarningCode.UNITLESS)
    scale = MM_PER_UNIT[stated]
    try:
        own, own_scale, _ = units_of(tags, file)
    except InputError:  # a $INSUNITS that is no integer: the stated unit replaces it, and that is said
        text = f"$INSUNITS {tags.insunits!r} is not a unit code; read as {stated} (--units {stated})"
    else:
        if own == "unitless" or own_scale == scale:
            return stated, scale, None  # the drawing says nothing else: no doubt to report
        text = (f"$INSUNITS says the drawing is in {own}, but --units {stated} overrides it: read as {stated} "
                f"({scale:g} mm per drawing unit, not {own_scale:g})")
    return stated, scale, WarningRecord(text, file, tags.insunits_line, None, "dxf", WarningCode.UNITS_OVERRIDDEN)


READERS = {suffix: read_dxf for suffix in SUFFIXES}  # what `importers.load` reads with this module
