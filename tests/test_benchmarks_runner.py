"""`python -m benchmarks`: its last line is one JSON object with every documented key (a tiny configuration).

No figure is judged (speed is never a test); the shape and the facts any run must show are.
"""

from __future__ import annotations

import json
import math
import sys

import pytest

from support import REPO

if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

KEYS = ("dxf_mb_per_s", "dxf_ratio_to_line_split", "dxf_read_s", "dxf_load_s", "ik_poses_per_s", "plan_seams_per_s",
        "compile_s", "peak_rss_mb", "batch_speedup_2_jobs", "batch_two_process_ceiling")


def test_the_last_line_is_json_with_every_key(monkeypatch, capsys):
    import benchmarks.__main__ as runner

    tiny = runner.Config(repeat=1, dxf_mb=0.2, ik_poses=2000, plan_seams=2, compile_seams=(10,), batch_drawings=2,
                         batch_seams=1)
    monkeypatch.setattr(runner, "QUICK", tiny)
    assert runner.main(["--quick"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    result = json.loads(lines[-1])
    assert len(lines) > 1  # the human-readable lines come before it
    for key in KEYS:
        assert key in result, key
    for key in KEYS:
        if key not in ("compile_s", "peak_rss_mb"):
            assert isinstance(result[key], float) and math.isfinite(result[key]) and result[key] > 0, key
    for key in ("compile_s", "peak_rss_mb"):
        assert sorted(result[key]) == ["10", "100", "1000", "10000"]
        assert [result[key][size] for size in ("100", "1000", "10000")] == [None, None, None]  # not run
    assert 0 < result["compile_s"]["10"] < 600
    # the child's own peak: a Python process with numpy, scipy and pinocchio loaded is well over 30 MB
    assert result["peak_rss_mb"]["10"] > 30
    assert result["machine"]["cpus"] >= 1 and result["config"]["compile_seams"] == [10]


def test_compile_sizes_are_checked(capsys):
    import benchmarks.__main__ as runner

    with pytest.raises(SystemExit):
        runner.main(["--compile-seams", "10,50"])
    assert "choose among 10,100,1000,10000" in capsys.readouterr().err


def test_skipped_measures_keep_their_keys_as_null(capsys):
    import benchmarks.__main__ as runner

    assert runner.main(["--quick", "--skip", "dxf,ik,plan,compile,batch"]) == 0
    result = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert all(result[key] is None for key in KEYS if key not in ("compile_s", "peak_rss_mb"))
    assert result["compile_s"] == result["peak_rss_mb"] == dict.fromkeys(("10", "100", "1000", "10000"))
    assert result["skipped"] == ["batch", "compile", "dxf", "ik", "plan"]
