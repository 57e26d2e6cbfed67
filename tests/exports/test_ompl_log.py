"""``hyperplan export ompl-benchmark``: OMPL's own script turns our log into its database."""

import sqlite3
import subprocess
import sys
from collections import Counter

import pytest

from hyperplan.cli import main
from hyperplan.errors import UserError
from hyperplan.exports.ompl_log import PLANNER_STATUS, collect, write_logs
from hyperplan.storage.store import open_store


def ompl_statistics(logs, db):
    """Run OMPL's ompl_benchmark_statistics.py (shipped in the ompl wheel we depend on)."""
    proc = subprocess.run([sys.executable, "-m", "ompl.ompl_benchmark_statistics", *map(str, logs), "-d", str(db)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return sqlite3.connect(db)


def test_log_becomes_ompl_database(tiny_run, tmp_path, capsys):
    assert main(["export", "ompl-benchmark", str(tiny_run), "--output", str(tmp_path / "logs")]) == 0
    out = capsys.readouterr().out
    with open_store(tiny_run) as store:
        results = store.results()
    records = [(r["budget"], rec) for r in results for rec in r["records"]]
    budgets = {b for b, _ in records}
    assert f"wrote {len(budgets)} experiment log(s)" in out
    db = ompl_statistics(sorted((tmp_path / "logs").glob("*.log")), tmp_path / "bench.db")
    # one experiment per problem and budget (the tiny run: one problem, two budgets)
    exps = db.execute("SELECT name, timelimit, runcount FROM experiments ORDER BY timelimit").fetchall()
    assert [e[1] for e in exps] == pytest.approx(sorted(budgets))
    assert all(e[0].startswith("fetch-box") for e in exps)
    # every run record is one run, under the planner entry of its configuration
    assert db.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == len(records)
    n_configs = {(r["budget"], str(sorted(r["config"].items()))) for r in results}
    assert db.execute("SELECT COUNT(DISTINCT experimentid || '-' || plannerid) FROM runs").fetchone()[0] == len(n_configs)
    names = {n for (n,) in db.execute("SELECT name FROM plannerConfigs")}
    assert all(n.startswith("geometric_") for n in names)
    # run properties under OMPL's names, with our values
    solved = db.execute("SELECT SUM(solved), SUM(time) FROM runs").fetchone()
    assert solved[0] == sum(rec["status"] == "exact" for _, rec in records)
    assert solved[1] == pytest.approx(sum(rec["time"] for _, rec in records))
    cols = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
    assert {"time", "solved", "approximate_solution", "solution_length", "solution_difference", "status"} <= cols
    status = Counter(s for (s,) in db.execute("SELECT status FROM runs"))
    expected = Counter({"exact": 6, "approximate": 5, "timeout": 4}.get(rec["status"], 7) for _, rec in records)
    assert status == expected
    enums = [d for (d,) in db.execute("SELECT description FROM enums WHERE name = 'status' ORDER BY value")]
    assert enums == list(PLANNER_STATUS)
    lengths = sorted(length for (length,) in db.execute("SELECT solution_length FROM runs WHERE solved = 1"))
    assert lengths == pytest.approx(sorted(rec["length"] for _, rec in records if rec["status"] == "exact"))
    # the script's own views were computed from our columns
    assert db.execute("SELECT COUNT(*) FROM bestPlannerConfigs").fetchone()[0] >= 1


def test_configurations_progress_and_failures(tmp_path):
    rec = {"problem": "p1", "run": 0, "status": "exact", "time": 0.5, "length": 3.0, "simplified_length": None,
           "goal_distance": 0.0, "cost_over_time": [[0.1, 4.0], [0.4, 3.0]], "checks": 100}
    approx = dict(rec, run=1, status="approximate", goal_distance=0.2, cost_over_time=[])
    results = [
        {"config": {"planner": "RRTstar", "range": 1.0}, "budget": 1.0, "status": "SUCCESS",
         "records": [rec, approx], "per_problem_losses": {"p1": 0.5}},
        {"config": {"planner": "RRTstar", "range": 2.0}, "budget": 1.0, "status": "SUCCESS",
         "records": [rec], "per_problem_losses": {"p1": 0.5}},
        {"config": {"planner": "RRTstar", "range": 2.0}, "budget": 1.0, "status": "CRASHED",
         "records": [], "per_problem_losses": None},
    ]
    logs = write_logs(collect(results, ["p1"]), tmp_path / "x", setup="test")
    db = ompl_statistics(logs, tmp_path / "x.db")
    assert db.execute("SELECT COUNT(*) FROM experiments").fetchone()[0] == 1
    rows = db.execute("SELECT p.name, p.settings, r.status, r.approximate_solution, r.solution_difference "
                      "FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY r.id").fetchall()
    assert [(r[0], r[2], r[3]) for r in rows] == [
        ("geometric_RRTstar_1", 6, 0), ("geometric_RRTstar_1", 5, 1), ("geometric_RRTstar_2", 6, 0),
        ("geometric_RRTstar_2", 7, None)]
    assert "range = 1.0" in rows[0][1] and "range = 2.0" in rows[2][1]
    assert rows[1][4] == pytest.approx(0.2)
    progress = db.execute("SELECT time, best_cost FROM progress ORDER BY runid, time").fetchall()
    assert progress == [(0.1, 4.0), (0.4, 3.0), (0.1, 4.0), (0.4, 3.0)]


def test_evaluate_octomap_jobs_are_their_own_experiments():
    rec = {"problem": "p1", "run": 0, "status": "exact", "time": 0.5, "length": 3.0, "simplified_length": None,
           "goal_distance": 0.0, "cost_over_time": [], "checks": 1}
    results = [{"job_id": f"optimized:abc|{rep}|t=1|/x/p1.yaml", "config": {"planner": "RRTConnect"},
                "budget": 1.0, "status": "SUCCESS", "records": [rec], "per_problem_losses": {"p1": 0.5}}
               for rep in ("mesh", "octomap@0.02")]
    assert sorted(collect(results)) == [("p1", 1.0), ("p1@octomap@0.02", 1.0)]


def test_bad_input(tmp_path, capsys):
    assert main(["export", "ompl-benchmark", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "hyperplan.sqlite" in err[0]
    results = [{"config": {"planner": "RRT"}, "budget": 1.0, "status": "CRASHED", "records": [],
                "per_problem_losses": None}]
    (tmp_path / "a_file").write_text("")
    with pytest.raises(UserError, match=r"a_file: cannot make the log folder"):
        write_logs(collect(results, ["p1"]), tmp_path / "a_file", setup="")
