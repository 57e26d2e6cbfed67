"""hyperplan table1: the grid as data, scaled budgets, resume after a kill, the merged table."""

import csv
import json
import math
import os
import signal
import subprocess
import sys
import time

import pytest

from hyperplan.cli import main
from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.experiments.table1 import (GridRun, GridSettings, agreement, load_grid, markdown, notes, planner_family,
                                          row_seed, run_grid, scaled_overrides, select_rows)
from tests.conftest import ROOT

PAPER = ROOT / "configs" / "paper"
CLASSES = ["box", "shelf", "table", "tall", "narrow", "mixed"]


def test_the_paper_grid_has_every_row_at_the_papers_budgets():
    rows = load_grid(PAPER)
    keys = [r.key for r in rows]
    expected = [f"{robot}-{loss}-{c}" for loss in ("L_q", "D_q") for robot in ("fetch", "baxter")
                for c in CLASSES] + ["fetch-C_q-box"]
    assert keys == expected and len(rows) == 25
    assert sorted(p.stem for p in PAPER.glob("*.yaml") if p.name != "published.yaml") == sorted(keys)
    for row in rows:
        cfg = load_config(row.config)
        assert cfg.loss.name == row.loss and len(cfg.problems) == 3
        assert all(f"/generated/{row.robot}/" in p for p in cfg.problems)
        if row.loss == "C_q":
            assert (cfg.max_budget, cfg.min_budget, cfg.brackets, cfg.test_budget) == (2187, 27, 4, 300)
            assert "AITstar" in cfg.space.parameters[cfg.space.names.index("planner")].choices
        else:
            assert (cfg.max_budget, cfg.brackets, cfg.test_budget) == (729, 7, 120)
            assert cfg.min_budget == pytest.approx(1 / 3)
        if row.problem_class == "mixed":
            assert [p.split("/")[-2] for p in cfg.problems] == ["box", "shelf", "table"]


def test_published_numbers_as_printed():
    rows = {r.key: r for r in load_grid(PAPER)}
    assert rows["fetch-L_q-box"].published == {"optimized": 0.17, "baseline": 0.27, "octomap": 0.30,
                                               "baseline_octomap": 1.51, "within_class": 0.12,
                                               "across_classes": 2.51}
    assert rows["baxter-L_q-narrow"].published["optimized"] is None          # N/A in the paper
    assert rows["fetch-L_q-narrow"].published["baseline"] == 495.04
    assert rows["baxter-D_q-mixed"].published["across_classes"] == 7.57
    assert rows["fetch-C_q-box"].not_reported == ("across_classes",)
    assert rows["fetch-C_q-box"].paper_planner == "AITstar"


def test_scale_multiplies_every_budget(tmp_path):
    row = next(r for r in load_grid(PAPER) if r.key == "fetch-L_q-box")
    s = GridSettings(out=tmp_path, scale=0.01)
    cfg = load_config(row.config, scaled_overrides(row.config, s, tmp_path / "x"))
    assert cfg.max_budget == pytest.approx(7.29) and cfg.min_budget == pytest.approx(7.29 / 3 ** 7)
    assert cfg.brackets == 7 and cfg.test_budget == pytest.approx(1.2) and cfg.output == tmp_path / "x"
    s = GridSettings(out=tmp_path, scale=0.01, iterations=2, workers=1)
    cfg = load_config(row.config, scaled_overrides(row.config, s, tmp_path / "x"))
    assert cfg.min_budget == pytest.approx(7.29 / 9) and cfg.brackets == 2 and cfg.workers == 1
    with pytest.raises(UserError, match="--scale: expected a positive factor"):
        GridSettings(out=tmp_path, scale=0)


def test_rows_are_seeded_apart_and_reproducibly(tmp_path):
    """Each row's optimizer seed comes from its key (the config's seed 0 is replaced); --seed shifts all."""
    rows = load_grid(PAPER)
    s = GridSettings(out=tmp_path, scale=0.01)
    seeds = {r.key: load_config(r.config, scaled_overrides(r.config, s, tmp_path / r.key, r.key)).seed
             for r in rows}
    assert len(set(seeds.values())) == len(rows)           # no two rows share a seed
    assert seeds["fetch-L_q-box"] == row_seed("fetch-L_q-box")   # the same in every process and run
    shifted = GridSettings(out=tmp_path, scale=0.01, seed=5)
    row = next(r for r in rows if r.key == "fetch-L_q-box")
    cfg = load_config(row.config, scaled_overrides(row.config, shifted, tmp_path / "x", row.key))
    assert cfg.seed == (row_seed("fetch-L_q-box") + 5) % 2**31 and cfg.optimizer == "bohb"
    assert s.key() != shifted.key()                          # a finished row is redone under another shift
    with pytest.raises(UserError, match="--seed: expected a non-negative integer"):
        GridSettings(out=tmp_path, seed=-1)


def test_select_rows():
    rows = load_grid(PAPER)
    assert [r.key for r in select_rows(rows, ["baxter-*-shelf", "fetch-C_q-box"])] == [
        "baxter-L_q-shelf", "baxter-D_q-shelf", "fetch-C_q-box"]
    with pytest.raises(UserError, match="--rows: 'fetch-X' matches no row; rows: fetch-L_q-box"):
        select_rows(rows, ["fetch-X"])


def _result(planner, values, key="fetch-L_q-box"):
    cols = dict(zip(["optimized", "baseline", "octomap", "baseline_octomap", "within_class", "across_classes"],
                    values))
    return {"key": key, "configuration": {"planner": planner}, "description": planner, "na_threshold": 600.0,
            "columns": {c: {"loss": v} for c, v in cols.items()}, "baseline": {"planner": "RRTConnect"},
            "budgets": {"min": 1, "max": 2, "iterations": 1, "test": 1}, "loss": "L_q", "engine": "native",
            "wall_seconds": 1.0, "sittings": 1, "optimization_finished": True}


def test_agreement_questions():
    rows = {r.key: r for r in load_grid(PAPER)}
    row = rows["fetch-L_q-box"]          # paper: BKPIECE 0.17 < 0.27, octomap 0.30 < 1.51, all finite
    same = agreement(row, _result("LBKPIECE1", [0.1, 0.2, 0.3, 0.9, 0.1, 5.0]))
    assert same == {"optimized < baseline": (True, True, True), "planner family": ("KPIECE", "KPIECE", True),
                    "octomap": (True, True, True), "other classes": (True, True, True)}
    other = agreement(row, _result("RRTConnect", [0.3, 0.2, 2.0, 0.9, 0.1, "inf"]))
    assert other == {"optimized < baseline": (False, True, False), "planner family": ("RRT", "KPIECE", False),
                     "octomap": (False, True, False), "other classes": (False, True, False)}
    # over 600 is N/A: both N/A cannot be compared; a missing run cannot tell
    na = agreement(rows["baxter-D_q-narrow"], _result("LBKPIECE1", [700, 800, 1.0, 2.0, 1, 1]))
    assert na["optimized < baseline"] == (None, True, None)      # the paper: 68.88 < N/A
    assert agreement(row, None)["optimized < baseline"] == (None, True, None)
    assert agreement(rows["fetch-C_q-box"], _result("AITstar", [1] * 6))["other classes"] == (True, None, None)
    assert planner_family("BITstar") == planner_family("AITstar") and planner_family("Mystery") == "Mystery"


def test_merged_markdown_layout(tmp_path):
    rows = load_grid(PAPER)
    grid = GridRun(rows, GridSettings(out=tmp_path, scale=0.5),
                   results={"fetch-L_q-box": _result("BKPIECE1", [0.1, 0.25, 0.3, 0.9, 0.1, 5.0])})
    md = markdown(grid).splitlines()
    assert md[0].startswith("| robot, loss | problem class | optimized planner configuration")
    assert md[2].split(" | ")[:2] == ["| **FETCH, L_q**", "Box"]
    cells = [c.strip() for c in md[2].split("|")]
    assert cells[4:11] == ["0.10 (0.17)", "0.25 (0.27)", "0.30 (0.30)", "0.90 (1.51)", "0.10 (0.12)",
                           "5.00 (2.51)", "2.50 (1.59)"]
    assert cells[11] == "agrees (yes / yes)"
    assert "(not run)" in md[3] and md[3].startswith("|  | Shelf")
    assert any(line.startswith("| **BAXTER, L_q**") for line in md)
    assert "n.r." in md[-1]                                 # the convergence row's across classes


def test_problems_with_a_start_or_goal_in_collision_are_marked(tmp_path):
    rows = load_grid(PAPER)
    stored = _result("BKPIECE1", [0.1, 0.25, 33.8, 33.9, 0.1, 5.0])
    stored["columns"]["octomap"]["invalid"] = ["fetch-box-0001"]
    # a row written before row.json kept the list: read from the row's own evaluation table
    older = _result("RRTConnect", [0.1, 0.2, 0.3, 0.4, 0.1, 0.2], key="fetch-L_q-shelf")
    (tmp_path / "fetch-L_q-shelf" / "evaluate").mkdir(parents=True)
    (tmp_path / "fetch-L_q-shelf" / "evaluate" / "table1.json").write_text(json.dumps(
        [{"columns": {"baseline, octomap": {"invalid_start_or_goal": ["fetch-shelf-0002"]}}}]))
    grid = GridRun(rows, GridSettings(out=tmp_path, scale=0.5),
                   results={"fetch-L_q-box": stored, "fetch-L_q-shelf": older})
    md = markdown(grid).splitlines()
    box = [c.strip() for c in md[2].split("|")]
    assert box[6:8] == ["33.80†1 (0.30)", "33.90 (1.51)"]
    shelf = [c.strip() for c in md[3].split("|")]
    assert shelf[6:8] == ["0.30 (43.03)", "0.40†1 (282.70)"]
    note = next(n for n in notes(grid) if n.startswith("†k"))
    assert "fetch-L_q-box octomap: fetch-box-0001" in note and "fetch-L_q-shelf baseline, octomap: fetch-shelf-0002" in note


TINY = """
problems: [{problem}]
loss: L_q
budgets: {{max: 0.3, iterations: 1}}
test_budget: 0.3
optimizer: {{name: hyperband, seed: 1}}
space: speed.yaml
engine: auto
workers: 2
"""


@pytest.fixture()
def tiny_grid(tmp_path):
    folder = tmp_path / "grid"
    folder.mkdir()
    lines = ["columns: [optimized, baseline, octomap, baseline_octomap, within_class, across_classes]", "rows:"]
    for key, problem in (("fetch-L_q-box", "fetch_box.yaml"), ("fetch-L_q-table", "fetch_table.yaml")):
        (folder / f"{key}.yaml").write_text(TINY.format(problem=ROOT / "scenes" / "problems" / problem))
        lines.append(f"  - {{key: {key}, configuration: x, planner: BKPIECE1, values: [1, 2, 1, 2, 1, 1]}}")
    (folder / "published.yaml").write_text("\n".join(lines) + "\n")
    return folder


@pytest.mark.slow   # a real grid killed and rerun; test_optimize keeps a real kill and resume in the default tier
def test_a_killed_grid_resumes_and_does_not_redo_finished_rows(tiny_grid, tmp_path):
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "hyperplan.cli", "table1", str(tiny_grid), "--scale", "1",
           "--across-per-class", "1", "--no-octomap", "--output", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                            cwd=ROOT)
    first = out / "fetch-L_q-box" / "row.json"
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and proc.poll() is None and not first.exists():
        time.sleep(0.2)
    assert first.exists(), "the first row did not finish"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    stamp = first.stat().st_mtime_ns
    assert (out / "table1.md").read_text().count("(not run)") == 1      # written as rows finish

    said = []
    s = GridSettings(out=out, scale=1, across_per_class=1, octomap=False)
    grid = run_grid(load_grid(tiny_grid), s, say=said.append)
    assert any("fetch-L_q-box: done before, not redone" in line for line in said)
    assert first.stat().st_mtime_ns == stamp
    second = json.loads((out / "fetch-L_q-table" / "row.json").read_text())
    assert second["optimization_finished"] and second["budgets"]["test"] == 0.3
    # across classes: the first problem of each of the five generated Fetch classes
    assert second["columns"]["across_classes"]["problems"] == 5
    assert second["columns"]["within_class"]["problems"] == 3       # the other files of scenes/problems
    for r in grid.results.values():
        assert all(c["loss"] is not None for c in r["columns"].values() if c["problems"])
    with open(out / "table1.csv") as fh:
        table = list(csv.reader(fh))
    assert [t[0] for t in table[1:]] == ["fetch-L_q-box", "fetch-L_q-table"]
    assert all(t[6] not in ("", "–") for t in table[1:])            # our optimized loss, both rows
    ratio = float(table[1][18])
    assert math.isclose(ratio, grid.results["fetch-L_q-box"]["columns"]["baseline"]["loss"]
                        / grid.results["fetch-L_q-box"]["columns"]["optimized"]["loss"], abs_tol=0.006)

    # the same command again: nothing is run
    said.clear()
    run_grid(load_grid(tiny_grid), s, say=said.append)
    assert sum("not redone" in line for line in said) == 2


def test_cli_errors(tmp_path, capsys):
    assert main(["table1", str(tmp_path / "nope")]) == 2
    assert "no such grid folder" in capsys.readouterr().err
    assert main(["table1", str(PAPER), "--rows", "kitchen"]) == 2
    assert "--rows: 'kitchen' matches no row" in capsys.readouterr().err
    assert main(["table1", str(PAPER), "--scale", "-1", "--estimate"]) == 2
    assert "--scale" in capsys.readouterr().err
