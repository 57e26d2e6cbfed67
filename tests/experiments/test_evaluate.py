"""hyperplan evaluate on a tiny real run: the Table I row, N/A, problem sets, resume after a kill."""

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
from hyperplan.errors import UserError
from hyperplan.study.config import load_run
from hyperplan.study.best_config import best_of_run
from hyperplan.experiments.evaluate import evaluate
from hyperplan.problems.sets import across_class_problems, within_class_problems
from hyperplan.experiments.tables import format_loss, markdown_table, write_tables
from hyperplan.storage.store import open_store
from tests.conftest import ROOT

PROBLEMS = ROOT / "scenes" / "problems"


@pytest.fixture(scope="module")
def run_dir(tiny_run_copy):
    return tiny_run_copy("evaluate")


@pytest.fixture(scope="module")
def across_root(tmp_path_factory):
    """A small 'generated' folder: one more Fetch problem, a Baxter one (other robot), a non-problem."""
    root = tmp_path_factory.mktemp("generated")
    (root / "fetch" / "table").mkdir(parents=True)
    text = (PROBLEMS / "fetch_table.yaml").read_text()
    text = text.replace("../../robots/fetch.yaml", str(ROOT / "robots" / "fetch.yaml"))
    text = text.replace("../table.yaml", str(ROOT / "scenes" / "table.yaml"))
    text = text.replace("id: fetch-table-nominal", "id: fetch-table-copy")
    (root / "fetch" / "table" / "problem0001.yaml").write_text(text)
    (root / "fetch" / "table" / "manifest.yaml").write_text("robot: fetch\ninstances: []\n")
    (root / "baxter").mkdir()
    b = (PROBLEMS / "baxter_table.yaml").read_text()
    (root / "baxter" / "p.yaml").write_text(b.replace("../../robots/", str(ROOT / "robots") + "/")
                                            .replace("../baxter_table.yaml", str(ROOT / "scenes" / "baxter_table.yaml")))
    return root


def test_problem_sets(run_dir, across_root):
    cfg = load_run(run_dir)
    within = within_class_problems(cfg)
    names = sorted(os.path.basename(p) for p in within)
    assert names == ["fetch_box_turned.yaml", "fetch_shelf.yaml", "fetch_table.yaml"]  # no Baxter, no training
    across = across_class_problems(cfg, across_root)
    assert [os.path.relpath(p, across_root) for p in across] == ["fetch/table/problem0001.yaml"]
    with pytest.raises(UserError, match="generated-root"):
        across_class_problems(cfg, across_root / "nope")


def test_table_row_and_resume(run_dir, across_root, capsys):
    cfg = load_run(run_dir)
    best = best_of_run(run_dir)
    ev = evaluate(cfg, best, within_class=True, across_classes=True, generated_root=across_root,
                  say=lambda s: None)
    vals = ev.values()
    assert list(vals) == ["optimized", "baseline", "octomap", "baseline, octomap", "within class",
                          "across classes"]
    assert ev.budget == 0.3 and ev.jobs_run == 2 * 2 + 3 + 1
    for title, v in vals.items():
        assert v is not None and v > 0, title
    within = next(c for c in ev.columns if c.title == "within class")
    assert len(within.per_problem) == 3
    assert math.isclose(within.loss, sum(within.per_problem.values()) / 3)
    # at t = 0.3 s a solved problem costs at most 0.3, an unsolved one t + d^2 > 0.3
    for c in ev.columns:
        for loss in c.per_problem.values():
            assert loss > 0

    # every job is in the store, one per (configuration, representation, problem)
    with open_store(run_dir / "evaluate") as store:
        rows = store.results(include_records=False)
    assert len(rows) == ev.jobs_run and all(r["status"] == "SUCCESS" for r in rows)

    # again: nothing re-run, the same numbers
    again = evaluate(cfg, best, within_class=True, across_classes=True, generated_root=across_root,
                     say=lambda s: None)
    assert again.jobs_run == 0 and again.jobs_reused == ev.jobs_run
    assert again.values() == vals

    files = write_tables([ev], run_dir / "evaluate")
    md = files["markdown"].read_text()
    assert "| problem class | optimized planner configuration | optimized | baseline | octomap |" in md
    assert best["planner"] in md
    with open(files["csv"]) as fh:
        table = list(csv.reader(fh))
    assert table[0][2:] == ["optimized", "baseline", "octomap", "baseline, octomap", "within class",
                            "across classes"]
    assert table[1][2] == format_loss(vals["optimized"])
    raw = json.loads(files["json"].read_text())
    assert raw[0]["columns"]["optimized"]["loss"] == vals["optimized"]

    # the paper's N/A convention: over the threshold
    ev.na_threshold = min(v for v in vals.values()) / 2
    assert markdown_table([ev]).count("N/A") == 6
    assert format_loss(math.inf) == "N/A" and format_loss(599.0) == "599.00" and format_loss(601.0) == "N/A"


def test_cli_with_a_config_file_and_budget(run_dir, tmp_path, capsys):
    best = tmp_path / "best.yaml"
    best.write_text("planner: RRTConnect\nparams: {range: 2.0}\n")
    out = tmp_path / "ev"
    rc = main(["evaluate", "--config", str(best), "--run-config", str(run_dir / "run.yaml"),
               "--time", "0.2", "--no-octomap", "--output", str(out), "--na-threshold", "0.5"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "RRTConnect, range=2" in text and "t = 0.2 s" in text
    md = (out / "table1.md").read_text()
    row = md.splitlines()[2].split("|")
    assert row[5].strip() == "–" and row[6].strip() == "–"   # octomap columns skipped


def test_user_errors(tmp_path, run_dir, capsys):
    assert main(["evaluate", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "run.yaml" in err and str(tmp_path) in err
    assert main(["evaluate", str(run_dir), "--time", "-1", "--output", str(tmp_path / "e")]) == 2
    assert "--time" in capsys.readouterr().err
    assert main(["evaluate", str(run_dir), "--across-classes", "--generated-root", str(tmp_path / "x"),
                 "--output", str(tmp_path / "e")]) == 2
    assert "generated-root" in capsys.readouterr().err


def test_killed_evaluate_reruns_only_what_is_missing(run_dir, tmp_path):
    out = tmp_path / "ev"
    cmd = [sys.executable, "-m", "hyperplan.cli", "evaluate", str(run_dir), "--within-class",
           "--output", str(out), "--workers", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                            cwd=ROOT)
    before = []
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.1)
        if (out / "hyperplan.sqlite").exists():
            with open_store(out) as s:
                before = s.results(include_records=False)
            if len(before) >= 2:
                break
    assert proc.poll() is None, "evaluate finished before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    with open_store(out) as s:
        before = s.results(include_records=False)
    total = 4 + 3
    assert 2 <= len(before) < total
    cfg = load_run(run_dir)
    ev = evaluate(cfg, best_of_run(run_dir), within_class=True, store_dir=out, say=lambda s: None)
    assert ev.jobs_reused == len(before) and ev.jobs_run == total - len(before)
    with open_store(out) as s:
        after = {r["job_id"]: r for r in s.results(include_records=False)}
    assert len(after) == total
    for r in before:
        assert after[r["job_id"]]["loss"] == r["loss"] and after[r["job_id"]]["wall_time"] == r["wall_time"]
