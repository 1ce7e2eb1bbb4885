"""The preview page's joint chart: each axis' angle and speed along the program with its limits, as
inline SVG (no script, no library: it draws offline and in any browser).

One panel per axis and quantity (6 rows: axes 1-6; 2 columns: angle in deg, speed in deg/s); in
each, the series as a polyline, the limits as dashed lines, and a red line at each time a check
fails (numbered as in the legend). Every element carries data attributes (axis, quantity, value)
so that tests and tools can read the chart back.
"""

from __future__ import annotations

import html

import numpy as np

from .scene import JointChart

PANEL_W, PANEL_H = 190, 46  # px of one panel's plot area
PAD_L, PAD_T, GAP_X, GAP_Y = 34, 16, 12, 8
SERIES_COLOUR = "#1f77b4"
LIMIT_COLOUR = "#d62728"
FAIL_COLOUR = "#d81b1b"


def _fmt(v: float) -> str:
    return f"{v:.1f}"


def _panel(chart: JointChart, axis: int, quantity: str, x0: float, y0: float) -> list[str]:
    t = chart.t
    if quantity == "angle":
        values, limits, unit = chart.angle_deg[:, axis], [float(v) for v in chart.angle_limits_deg[axis]], "deg"
    else:
        lim = float(chart.speed_limits_deg_s[axis])
        values, limits, unit = chart.speed_deg_s[:, axis], [-lim, lim], "deg/s"
    lo = min(float(np.min(values)), *limits)
    hi = max(float(np.max(values)), *limits)
    span = hi - lo if hi > lo else 1.0
    lo, hi = lo - 0.05 * span, hi + 0.05 * span
    t0, t1 = float(t[0]), float(t[-1]) if t[-1] > t[0] else float(t[0]) + 1.0

    def x(tv):
        return x0 + (np.asarray(tv, dtype=float) - t0) / (t1 - t0) * PANEL_W

    def y(v):
        return y0 + PANEL_H - (np.asarray(v, dtype=float) - lo) / (hi - lo) * PANEL_H

    name = f"axis {axis + 1} {quantity} ({unit})"
    out = [f'<g class="panel" data-axis="{axis + 1}" data-quantity="{quantity}">',
           f'<rect x="{_fmt(x0)}" y="{_fmt(y0)}" width="{PANEL_W}" height="{PANEL_H}" fill="#fff" stroke="#bbb"/>',
           f'<text x="{_fmt(x0)}" y="{_fmt(y0 - 3)}" font-size="10">{html.escape(name)}</text>']
    for k, limit in enumerate(limits):
        yl = float(y(limit))
        out.append(f'<line class="limit" data-axis="{axis + 1}" data-quantity="{quantity}" data-value="{limit:.3f}" '
                   f'x1="{_fmt(x0)}" x2="{_fmt(x0 + PANEL_W)}" y1="{_fmt(yl)}" y2="{_fmt(yl)}" '
                   f'stroke="{LIMIT_COLOUR}" stroke-dasharray="4 3" stroke-width="1"/>')
        out.append(f'<text x="{_fmt(x0 - 3)}" y="{_fmt(yl + 3)}" font-size="8" text-anchor="end">{limit:.0f}</text>')
    for t_fail, fail_axis, number in chart.marks:
        xf = float(x(t_fail))
        own = fail_axis is None or fail_axis == axis + 1
        out.append(f'<line class="failure-mark" data-failure="{number}" data-t="{t_fail:.4f}" '
                   f'x1="{_fmt(xf)}" x2="{_fmt(xf)}" y1="{_fmt(y0)}" y2="{_fmt(y0 + PANEL_H)}" '
                   f'stroke="{FAIL_COLOUR}" stroke-width="{2 if own else 1}" opacity="{1.0 if own else 0.35}"/>')
        if own:
            out.append(f'<text x="{_fmt(xf + 2)}" y="{_fmt(y0 + 9)}" font-size="9" fill="{FAIL_COLOUR}">{number}</text>')
    points = " ".join(f"{a:.1f},{b:.1f}" for a, b in zip(x(t), y(values)))
    out.append(f'<polyline class="series" data-axis="{axis + 1}" data-quantity="{quantity}" points="{points}" '
               f'fill="none" stroke="{SERIES_COLOUR}" stroke-width="1"/>')
    out.append("</g>")
    return out


def chart_svg(chart: JointChart) -> str:
    """The chart as one <svg> element: 12 panels (axes 1-6 x angle, speed), time along x in s."""
    width = PAD_L + 2 * PANEL_W + GAP_X + PAD_L
    height = PAD_T + 6 * (PANEL_H + GAP_Y + PAD_T) + 12
    parts = [f'<svg id="cad2robot-joint-chart-svg" xmlns="http://www.w3.org/2000/svg" width="{width}" '
             f'height="{height}" font-family="sans-serif">']
    for axis in range(6):
        y0 = PAD_T + axis * (PANEL_H + GAP_Y + PAD_T)
        for col, quantity in enumerate(("angle", "speed")):
            parts += _panel(chart, axis, quantity, PAD_L + col * (PANEL_W + GAP_X + PAD_L), y0)
    t0, t1 = float(chart.t[0]), float(chart.t[-1])
    parts.append(f'<text x="{PAD_L}" y="{height - 2}" font-size="9">t = {t0:.2f} s to {t1:.2f} s '
                 f'(dashed: limits; red: where a check fails)</text>')
    parts.append("</svg>")
    return "".join(parts)


def chart_html(chart: JointChart | None, open_: bool) -> str:
    """The chart's panel (bottom right) with a button that shows or hides it; empty without a trajectory."""
    if chart is None:
        return ""
    display = "block" if open_ else "none"
    return (
        '<div id="cad2robot-joint-chart" style="position:absolute;right:8px;bottom:8px;z-index:11;'
        "background:rgba(255,255,255,0.92);padding:4px 6px;border-radius:4px;font:11px sans-serif;"
        'max-height:92vh;overflow:auto">'
        '<button id="cad2robot-chart-toggle" type="button" onclick="var b=document.getElementById('
        "'cad2robot-joint-chart-body');b.style.display=b.style.display=='none'?'block':'none';\">"
        "joint chart</button>"
        f'<div id="cad2robot-joint-chart-body" style="display:{display}">{chart_svg(chart)}</div></div>'
    )
