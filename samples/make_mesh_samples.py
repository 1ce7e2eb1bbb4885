"""Regenerate the mesh samples of samples/ (3D models, docs/seams.md).

Run `python samples/make_mesh_samples.py [OUT_DIR]`; the output is byte-identical run after run.

- `tjoint_labelled.obj`: a T-joint (web standing on a base plate) as OBJ objects, with one fillet
  seam drawn as `l` lines on WELD-labelled objects (approach, weld, escape).
- `tjoint_plates.stl`: the same two plates as one STL with no seams: `--detect-seams` finds the two
  fillets where the web meets the base.
- `tube_frame.stl`: four square tubes (modelled as solid bars) standing on a base plate at the
  corners of a square, for `--detect-seams`: one closed fillet seam round the foot of each tube.
"""

from __future__ import annotations

import struct
import sys
from pathlib import Path

# the T-joint: base 300 x 200 x 10 mm, web 300 x 10 x 80 mm standing on it along x at y = 95..105
BASE = ((0.0, 0.0, 0.0), (300.0, 200.0, 10.0))
WEB = ((0.0, 95.0, 10.0), (300.0, 105.0, 90.0))
# the frame: base 300 x 300 x 10 mm, four 40 x 40 x 60 mm tubes, their feet 40 mm in from the edges
FRAME_BASE = ((0.0, 0.0, 0.0), (300.0, 300.0, 10.0))
TUBES = tuple(((x, y, 10.0), (x + 40.0, y + 40.0, 70.0)) for y in (40.0, 220.0) for x in (40.0, 220.0))

WELD = "WELD 0 180 22.5 8 0"
APPROACH = "WELD 1 0 0 200 0"
ESCAPE = "WELD 1 0 0 200 10"


def box(lo, hi) -> tuple[list[tuple[float, float, float]], list[tuple[int, int, int]]]:
    """The 8 corners and 12 outward (counter-clockwise from outside) triangles of an axis-aligned box."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    corners = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]  # index = 4z + 2y + x
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    triangles = []
    for a, b, c, d in quads:
        triangles += [(a, b, c), (a, c, d)]
    return corners, triangles


def _num(value: float) -> str:
    return f"{value:g}"


def tjoint_obj() -> bytes:
    lines = ["# cad2robot sample: T-joint with one fillet seam drawn as WELD-labelled OBJ lines (mm)"]
    count = 0
    for name, (lo, hi) in (("BASE", BASE), ("WEB", WEB)):
        corners, triangles = box(lo, hi)
        lines.append(f"o {name}")
        lines += [f"v {_num(x)} {_num(y)} {_num(z)}" for x, y, z in corners]
        lines += [f"f {a + 1 + count} {b + 1 + count} {c + 1 + count}" for a, b, c in triangles]
        count += len(corners)
    # the seam at the web's +y foot (y = 105, z = 10), approach and escape 30 mm out and up
    start, end = (20.0, 105.0, 10.0), (280.0, 105.0, 10.0)
    points = [(20.0, 135.0, 40.0), start, (150.0, 105.0, 10.0), end, (280.0, 135.0, 40.0)]
    lines += [f"v {_num(x)} {_num(y)} {_num(z)}" for x, y, z in points]
    first = count + 1
    lines += [f"o {APPROACH}", f"l {first} {first + 1}",
              f"o {WELD}", f"l {first + 1} {first + 2} {first + 3}",
              f"o {ESCAPE}", f"l {first + 3} {first + 4}"]
    return ("\n".join(lines) + "\n").encode("ascii")


def stl(solids, title: str) -> bytes:
    """A binary STL of the boxes (each its own closed body), normals from the right-hand rule."""
    facets = []
    for lo, hi in solids:
        corners, triangles = box(lo, hi)
        for tri in triangles:
            a, b, c = (corners[k] for k in tri)
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = sum(x * x for x in n) ** 0.5
            facets.append(struct.pack("<12fH", *(x / length for x in n), *a, *b, *c, 0))
    header = title.encode("ascii")[:80].ljust(80, b" ")
    return header + struct.pack("<I", len(facets)) + b"".join(facets)


SAMPLES = {
    "tjoint_labelled.obj": tjoint_obj,
    "tjoint_plates.stl": lambda: stl([BASE, WEB], "cad2robot sample: T-joint, two plates (mm)"),
    "tube_frame.stl": lambda: stl([FRAME_BASE, *TUBES], "cad2robot sample: four tubes on a base plate (mm)"),
}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out_dir = Path(argv[0]) if argv else Path(__file__).resolve().parent
    out_dir.mkdir(parents=True, exist_ok=True)
    for name, build in SAMPLES.items():
        (out_dir / name).write_bytes(build())
        print(out_dir / name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
