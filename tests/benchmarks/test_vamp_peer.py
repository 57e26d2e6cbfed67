"""benchmarks/vamp_peer.py: VAMP's own RRTC as an optional peer; without the `vamp` module it says how to get it."""

import json
import subprocess
import sys

import pytest

from tests.conftest import ROOT

SCRIPT = str(ROOT / "benchmarks" / "vamp_peer.py")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], check=False, capture_output=True, text=True, cwd=ROOT, timeout=600)


def test_without_vamp_one_line_points_at_the_build_notes(tmp_path):
    try:
        import vamp  # noqa: F401
        pytest.skip("vamp is installed in this Python")
    except ImportError:
        pass
    proc = run(str(tmp_path))
    assert proc.returncode == 1 and proc.stdout == ""
    (line,) = proc.stderr.strip().splitlines()
    assert "pip install vamp-planner==0.6.4" in line and "shared/reference/vamp.md" in line


def test_peer_plans_the_every_kth_problems_of_each_set(tmp_path):
    pytest.importorskip("vamp")
    from hyperplan.problems.mbm_import import import_mbm
    import_mbm("fetch", tmp_path, class_name="table", limit=10)
    proc = run(str(tmp_path), "--every", "5", "--problems")
    assert proc.returncode == 0, proc.stderr
    rows = [json.loads(line) for line in proc.stdout.splitlines()]
    assert [(r["kind"], r.get("index")) for r in rows[:2]] == [("problem", 1), ("problem", 6)]
    total = rows[-1]
    assert total["kind"] == "all" and total["robot"] == "fetch" and total["problems"] == 2
    assert total["solved"] <= total["valid"] <= 2
    assert (total["median_ms"] > 0) if total["solved"] else total["median_ms"] is None
