"""A tiny real optimization run (fetch_box, budgets 0.1..0.3 s, 6 evaluations) for the report tests."""

from __future__ import annotations

from pathlib import Path

from hyperplan.study.config import load_config
from hyperplan.study.optimize import run_optimization
from tests.conftest import ROOT

CONFIG = f"""
problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]
loss: L_q
budgets: {{min: 0.1, max: 0.3, eta: 3}}
optimizer: {{name: hyperband, seed: 3, brackets: 2, confirm: 1}}   # no repeats: an exact count
space: speed.yaml
engine: python
workers: 2
output: run
"""


def make_tiny_run(folder: Path) -> Path:
    """Run (or resume) the tiny optimization in ``folder``; returns its run directory.

    Tests take it through the session's ``tiny_run_copy`` fixture (conftest.py), which runs it once and
    hands each module its own copy; call this directly only to test the run itself."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "tiny.yaml"
    path.write_text(CONFIG)
    summary = run_optimization(load_config(path), say=lambda s: None)
    assert summary["finished"] and summary["best"] is not None
    return folder / "run"
