"""The final re-evaluation: the baseline per loss, evaluate --baseline PLANNER --baseline-param k=v,
and saying plainly when the tuned configuration loses, and why it may have."""

import math

import pytest

from hyperplan.study.baseline import default_baseline, explain_comparison
from hyperplan.cli import main
from hyperplan.study.config import load_run
from hyperplan.study.best_config import best_of_run
from hyperplan.experiments.evaluate import evaluate
from hyperplan.storage.store import open_store


def explain(best, baseline, loss="L_q"):
    return explain_comparison(best, baseline, loss_name=loss, min_budget=0.5, max_budget=4.5)


def test_win():
    assert explain(0.085, 0.395) == ["baseline / best = 4.65: the tuned configuration wins"]


def test_loss_on_easy_problems_names_both_reasons():
    lines = explain(0.1, 0.021)
    assert lines[0].startswith("the tuned configuration LOSES to default RRTConnect: baseline / best = 0.21")
    assert "too easy" in lines[1] and "0.021 s of the 4.5 s" in lines[1]
    assert "budgets (0.5..4.5 s) may be too small" in lines[2]


def test_loss_on_hard_problems_blames_budgets_only():
    lines = explain(3.0, 2.0)
    assert "LOSES" in lines[0] and len(lines) == 2 and "budgets" in lines[1]
    lines = explain(1.3, 1.1, loss="C_q")   # a cost ratio: no "too easy" from seconds
    assert len(lines) == 2


def test_unfinished():
    assert "did not finish" in explain(math.inf, 1.0)[0]
    assert explain(math.inf, math.inf) == ["neither configuration finished the re-evaluation"]


@pytest.fixture(scope="module")
def run_dir(tiny_run_copy):
    return tiny_run_copy("baseline")


def test_default_per_loss():
    assert default_baseline("L_q") == default_baseline("D_q") == {"planner": "RRTConnect"}
    assert default_baseline("C_q") == {"planner": "RRTstar"}
    default_baseline("C_q")["planner"] = "changed"      # a copy each time
    assert default_baseline("C_q") == {"planner": "RRTstar"}


def test_evaluate_runs_the_given_baseline(run_dir, tmp_path):
    cfg = load_run(run_dir)
    baseline = {"planner": "PRM", "max_nearest_neighbors": 4}
    ev = evaluate(cfg, best_of_run(run_dir), octomap=False, baseline=baseline, store_dir=tmp_path / "ev",
                  say=lambda s: None)
    assert ev.baseline == baseline
    with open_store(tmp_path / "ev") as store:
        configs = [r["config"] for r in store.results(include_records=False)]
    assert baseline in configs and len(configs) == 2


def test_cli_baseline_flags(run_dir, tmp_path, capsys):
    out = tmp_path / "cli"
    assert main(["evaluate", str(run_dir), "--no-octomap", "--output", str(out),
                 "--baseline", "RRTConnect", "--baseline-param", "range=3.5"]) == 0
    assert "baseline: RRTConnect, range=3.5." in (out / "table1.md").read_text()
    capsys.readouterr()
    assert main(["evaluate", str(run_dir), "--output", str(out), "--baseline", "RRTConnect",
                 "--baseline-param", "colour=red"]) == 2
    err = capsys.readouterr().err
    assert "--baseline: planner RRTConnect has no parameter 'colour'; valid:" in err
    assert main(["evaluate", str(run_dir), "--output", str(out), "--baseline", "Nope"]) == 2
    assert "has no planner 'Nope'" in capsys.readouterr().err
    assert main(["evaluate", str(run_dir), "--output", str(out), "--baseline-param", "range=1"]) == 2
    assert "--baseline-param needs --baseline" in capsys.readouterr().err
