"""fetch-models also unpacks VAMP's headers and licence, into a cache that already holds the models."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _sdist() -> Path | None:
    for p in (os.environ.get("HYPERPLAN_SDIST"), "/tmp/vsd/vamp_planner-0.6.4.tar.gz"):
        if p and Path(p).is_file():
            return Path(p)
    return None


@pytest.mark.skipif(_sdist() is None, reason="no local copy of the vamp-planner sdist (set HYPERPLAN_SDIST)")
def test_headers_are_added_to_a_cache_made_before_them(tmp_path):
    root = tmp_path / "models" / "vamp-planner-0.6.4"
    (root / "fetch").mkdir(parents=True)
    (root / ".complete").write_text("vamp-planner==0.6.4\n")
    (root / "fetch" / "kept.txt").write_text("the models are not fetched again")
    # stdlib only, from the source tree: what setup runs before the package is installed
    env = {**os.environ, "HYPERPLAN_CACHE": str(tmp_path), "HYPERPLAN_SDIST": str(_sdist())}
    proc = subprocess.run([sys.executable, "-S", "-m", "hyperplan.robot.models"], cwd=ROOT, capture_output=True,
                          text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    assert (root / "fetch" / "kept.txt").exists()
    vamp = root / "vamp"
    assert (vamp / "include" / "vamp" / "robots" / "fetch.hh").is_file()
    assert (vamp / "include" / "vamp" / "planning" / "validate.hh").is_file()
    assert "Apache License" in (vamp / "LICENSE.txt").read_text()
    assert not (vamp / "include" / "vamp" / "resources").exists()
