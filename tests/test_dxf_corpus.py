"""DXF reader against the real-world corpus in ../shared/dxf-corpus and its reference truth.

Per file: paths per layer (count, types, exact and flattened length in mm), layers, points, units, |z|;
files the project refuses by design get a clean InputError instead, each with its reason.
"""

from __future__ import annotations

import collections
import json
import os
from pathlib import Path

import numpy as np
import pytest

from importers.dxf import read_dxf
from importers.errors import InputError
from cad2robot.core.curves import Ellipse

CORPUS = Path(os.environ.get("CAD2ROBOT_DXF_CORPUS") or Path(__file__).resolve().parents[2] / "shared" / "dxf-corpus")
TRUTH = sorted((CORPUS / "truth").glob("*.json")) if (CORPUS / "truth").is_dir() else []

# Files the reference reader read, but which the project refuses on purpose (docs/sources.md
# section 6 and the reader's contract): the words the InputError must contain, and why.
REFUSED = {
    "acad_bin_dxf_r12.dxf": (("binary DXF", "ASCII DXF"), "binary DXF is rejected with advice, not read"),
    "acad_bin_dxf_r13.dxf": (("binary DXF", "ASCII DXF"), "binary DXF is rejected with advice, not read"),
    "acad_bin_dxf_r14.dxf": (("binary DXF", "ASCII DXF"), "binary DXF is rejected with advice, not read"),
    "bad_decimal_comma.dxf": (("decimal comma",), "a decimal comma is an error, not something to guess at"),
    # the reference's strict reader refuses it too ("found ENDSEC tag without previous SECTION
    # tag"); only its recovery mode guesses. Header variables sit outside any section, so the
    # drawing's units and code page cannot be trusted: fail closed.
    "bad_recover01_noheader_trailing_ws.dxf": (("ENDSEC",), "DXF structure error: ENDSEC outside a section"),
}

# Where the reference reader itself is wrong, what the file really holds, with the evidence.
CORRECTIONS = {
    # The two LINEs at DXF lines 1651 and 1677 (8 units long each) carry handles 10 and 11, the
    # handles of the *MODEL_SPACE BLOCK and ENDBLK records. The reference keys entities by
    # handle and drops them; DXF model space is every entity of the ENTITIES section, by
    # position, so they are two more model-space paths.
    "r13_duplicate_handles_dos850.dxf": {"CK_LEVEL_1": (2, 16.0, {"LINE": 2}, (1651, 1677))},
}


def _ids():
    if not TRUTH:
        reason = f"DXF corpus not found at {CORPUS} (set CAD2ROBOT_DXF_CORPUS to its folder)"
        return [pytest.param(None, marks=pytest.mark.skip(reason=reason), id="corpus-absent")]
    return [pytest.param(path, id=json.loads(path.read_text())["file"]) for path in TRUTH]


@pytest.mark.parametrize("truth_path", _ids())
def test_corpus_file(truth_path):
    truth = json.loads(truth_path.read_text())
    path = CORPUS / truth["file"]
    if truth["file"] in REFUSED:
        words, reason = REFUSED[truth["file"]]
        with pytest.raises(InputError) as info:
            read_dxf(path)
        message = str(info.value)
        assert all(word in message for word in words), f"{reason}: got {message!r}"
        assert "\n" not in message and info.value.file == str(path)
        return

    drawing = read_dxf(path)
    scale = truth["scale_to_mm"] or 1.0
    assert drawing.scale_to_mm == pytest.approx(scale)

    expected = {}
    for layer, item in truth["path_summary"]["per_effective_layer"].items():
        expected[layer] = [item["count"], item["length"] * scale, collections.Counter(item["types"])]
    for layer, (count, length, types, lines) in CORRECTIONS.get(truth["file"], {}).items():
        found = [c for c in drawing.curves if c.layer == layer and c.source.line in lines]
        assert len(found) == count and sum(c.primitive.length for c in found) == pytest.approx(length * scale)
        expected[layer][0] += count
        expected[layer][1] += length * scale
        expected[layer][2].update(types)

    got = collections.defaultdict(lambda: [0, 0.0, collections.Counter(), 0.0])
    for curve in drawing.curves:
        entry = got[curve.layer]
        entry[0] += 1
        entry[1] += curve.primitive.length
        # the reference names an arc or circle that a non-uniform INSERT scale turned into an
        # ellipse ELLIPSE; our `kind` stays the entity type and the primitive is the Ellipse
        kind = "ELLIPSE" if curve.kind in ("ARC", "CIRCLE") and isinstance(curve.primitive, Ellipse) else curve.kind
        entry[2][kind] += 1
        entry[3] += float(np.linalg.norm(np.diff(curve.points_mm, axis=0), axis=1).sum())

    assert sorted(got) == sorted(expected), "layers with paths differ"
    for layer, (count, length, types) in expected.items():
        n, exact, kinds, flat = got[layer]
        assert n == count, f"layer {layer!r}: {n} paths, reference {count}"
        assert dict(kinds) == dict(types), f"layer {layer!r}: entity types"
        # exact primitive lengths against the reference's exact lengths
        assert exact == pytest.approx(length, rel=1e-7, abs=1e-9), f"layer {layer!r}: exact length"
        # flattening at the chord tolerance only ever shortens a curve, and only a little
        assert flat <= exact * (1 + 1e-12) + 1e-9, f"layer {layer!r}: flattened longer than the curve"
        assert flat >= exact * (1 - 5e-3) - 1e-3 * n, f"layer {layer!r}: flattened {flat} vs {exact}"

    # the reference adds "0" and "Defpoints" to a layer table that lacks them
    table = set(truth["layer_table"])
    assert set(drawing.layers) <= table
    assert table - set(drawing.layers) <= {"0", "Defpoints"}

    points = truth["path_summary"]["nonpath_records"].get("POINT", 0)
    assert len(drawing.points) == points

    max_z = max([float(np.abs(c.points_mm[:, 2]).max()) for c in drawing.curves] or [0.0])
    truth_z = truth["path_summary"]["max_abs_z"] * scale
    assert max_z == pytest.approx(truth_z, rel=1e-6, abs=0.05 * scale)
