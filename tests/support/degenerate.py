"""Near-degenerate drawings the way CAD programs make them: tiny kinks, gaps near the join
tolerance, bulges rounded to four decimals, sub-micron segments. For the property tests.

Every drawing is a seam on a 300 x 200 mm plate (3DFACE at z = 0, the book's placement) that
plans on the shipped cells when nothing is degenerate; `outcome` plans it and says what came out.
"""

from __future__ import annotations

import math

from .dxfwriter import DxfWriter

WELD = "WELD 0 150 21.3 10 {zone}"
APPROACH = "WELD 1 0 0 0 100 0"
ESCAPE = "WELD 1 0 0 0 100 20"
JOIN_TOL_MM = 0.01  # the reader's default --join-tol-mm

# bulges as CAD files store them, rounded: tan(sweep / 4) of a quarter, an eighth, a sixth and
# a half circle and of 60 degrees, either way round
COMMON_BULGES = (0.4142, -0.4142, 0.1989, -0.1989, 0.2679, -0.2679, 1.0, -1.0, 0.5774, -0.5774, 0.0)


def plate(dxf: DxfWriter) -> None:
    dxf.face("PLATE", [(0.0, 0.0, 0.0), (300.0, 0.0, 0.0), (300.0, 200.0, 0.0), (0.0, 200.0, 0.0)])


def _polar(origin, length_mm, angle_deg):
    a = math.radians(angle_deg)
    return (origin[0] + length_mm * math.cos(a), origin[1] + length_mm * math.sin(a), origin[2])


def kinked_lines(kink_deg: float, *, zone: int = 0, drawn_approach: bool = False, gap_mm: float = 0.0,
                 heading_deg: float = 0.0) -> DxfWriter:
    """Two 80 mm weld LINEs meeting at a kink of `kink_deg` (0 = straight on), the second one
    starting `gap_mm` after the first one's end (along the first one's direction, then sideways)."""
    dxf = DxfWriter("mm")
    plate(dxf)
    p0 = (70.0, 100.0, 0.0)
    p1 = _polar(p0, 80.0, heading_deg)
    q1 = _polar(p1, gap_mm, heading_deg + 90.0)
    p2 = _polar(q1, 80.0, heading_deg + kink_deg)
    label = WELD.format(zone=zone)
    if drawn_approach:
        dxf.line(APPROACH, (p0[0], p0[1], 40.0), p0)
    dxf.line(label, p0, p1)
    dxf.line(label, q1, p2)
    if drawn_approach:
        dxf.line(ESCAPE, p2, (p2[0], p2[1], 40.0))
    return dxf


def bulged_polyline(bulge: float, *, zone: int = 0, closed: bool = False) -> DxfWriter:
    """An LWPOLYLINE seam: a 60 mm straight, an arc of bulge `bulge` over 60 mm of chord, then a
    straight that continues the arc's end tangent as the rounded bulge gives it (to the 4th decimal)."""
    dxf = DxfWriter("mm")
    plate(dxf)
    a, b = (80.0, 60.0), (140.0, 60.0)
    c = (200.0, 60.0) if abs(bulge) < 0.05 else (170.0, 60.0 + 30.0 * (1.0 if bulge > 0 else -1.0))
    sweep = 4.0 * math.atan(bulge)
    chord = math.atan2(c[1] - b[1], c[0] - b[0])
    leave = chord + sweep / 2.0  # the arc's tangent at its end
    length = 40.0
    d = (c[0] + length * math.cos(round(leave, 4)), c[1] + length * math.sin(round(leave, 4)))
    if not 5.0 < d[1] < 195.0:
        d = (c[0] + length, c[1])
    points = [a, b, c, d]
    bulges = [0.0, bulge, 0.0, 0.0]
    dxf.lwpolyline(WELD.format(zone=zone), points, closed=closed, bulges=bulges)
    return dxf


def short_segment(length_mm: float, *, where: str = "between", zone: int = 0) -> DxfWriter:
    """A weld of two 80 mm LINEs with a LINE of `length_mm` between them (or at the end, or alone),
    or an LWPOLYLINE with two vertices `length_mm` apart ("polyline")."""
    dxf = DxfWriter("mm")
    plate(dxf)
    label = WELD.format(zone=zone)
    p0, p1 = (70.0, 100.0, 0.0), (150.0, 100.0, 0.0)
    q = (150.0 + length_mm, 100.0, 0.0)
    p2 = (q[0] + 80.0, 100.0, 0.0)
    if where == "between":
        dxf.line(label, p0, p1)
        dxf.line(label, p1, q)
        dxf.line(label, q, p2)
    elif where == "end":
        dxf.line(label, p0, p1)
        dxf.line(label, p1, q)
    elif where == "alone":
        dxf.line(label, p1, q)
    else:
        dxf.lwpolyline(label, [p0[:2], p1[:2], q[:2], p2[:2]])
    return dxf
