import csv

import pytest

from hyperplan.storage.store import open_study
from hyperplan.storage.export import write_csv


@pytest.fixture
def store(tmp_path):
    s = open_study(tmp_path, {"loss": "L_q"}, ["loss"])
    yield s
    s.close()


def test_csv_columns_for_conditional_parameters(store, tmp_path):
    jobs = [
        ("j0", {"planner": "PRM", "max_nearest_neighbors": 5}, "SUCCESS", 0.4, {"p1": 0.3, "p2": 0.5}),
        ("j1", {"planner": "RRT", "range": 10.5, "goal_bias": 0.05, "intermediate_states": True},
         "SUCCESS", 0.2, {"p1": 0.1, "p2": 0.3}),
        ("j2", {"planner": "KPIECE", "range": 3.0, "projection": "end effector"},
         "CRASHED", None, None),
    ]
    for i, (jid, cfg, status, loss, per) in enumerate(jobs):
        store.log_ask(jid, cfg, 1.0, iteration=0, bracket=1, rung=0)
        store.log_result(jid, status, loss, per, None, 1.25 + i, f"w{i}")
    out = tmp_path / "results.csv"
    assert write_csv(store, out) == 3
    with open(out, newline="") as fh:
        reader = csv.DictReader(fh)
        header = reader.fieldnames
        rows = list(reader)
    assert header == ["job_id", "iteration", "bracket", "rung", "budget", "status", "loss",
                      "wall_time", "worker", "engine", "ompl_version", "planner", "max_nearest_neighbors", "range",
                      "goal_bias", "intermediate_states", "projection", "loss[p1]", "loss[p2]"]
    assert rows[0]["max_nearest_neighbors"] == "5" and rows[0]["range"] == ""
    assert rows[1]["range"] == "10.5" and rows[1]["intermediate_states"] == "true"
    assert rows[1]["max_nearest_neighbors"] == "" and rows[1]["loss[p1]"] == "0.1"
    assert rows[2]["projection"] == "end effector" and rows[2]["status"] == "CRASHED"
    assert rows[2]["loss"] == "" and rows[2]["loss[p2]"] == "" and rows[2]["wall_time"] == "3.25"
    assert [r["job_id"] for r in rows] == ["j0", "j1", "j2"]
    assert all(len(r) == len(header) for r in rows)
