"""Tuned vs default: too easy and within noise are said instead of a win."""

import numpy as np
import pytest

from hyperplan.study.baseline import explain_comparison
from hyperplan.study.comparison import Comparison, repeat_spread, side_of, too_easy
from hyperplan.study.losses import get_loss
from hyperplan.planning.records import RunRecord

LOSS = get_loss("L_q")


def records(times_by_problem):
    return {p: [RunRecord(p, k, "exact", float(t), 1.0, None, None, 0.0, (), 10) for k, t in enumerate(ts)]
            for p, ts in times_by_problem.items()}


def side(name, times, seed=0):
    recs = records(times)
    loss = LOSS.evaluate(recs, 1.0)[0]
    return side_of(name, {"planner": "RRTConnect"}, loss, recs, LOSS, 1.0, seed=seed)


def test_sub_millisecond_problems_are_too_easy_and_no_win_is_claimed():
    rng = np.random.default_rng(0)
    default = side("default", {f"p{i}": rng.uniform(3e-5, 4e-5, 500) for i in range(3)})
    tuned = side("tuned", {f"p{i}": rng.uniform(1.9e-5, 2.1e-5, 500) for i in range(3)})
    cmp = Comparison(tuned, default, 1.0, "L_q")
    warning = too_easy(default)
    assert warning.startswith("too easy to tune: default RRTConnect solves all 3 problem(s) in <= 0.0")
    assert "make the class harder" in warning.lower()
    assert cmp.verdict() == "too easy"
    assert "no evidence that tuning helped" in cmp.headline()
    assert "solved: tuned 3/3 problems (1500/1500 runs), default 3/3" in cmp.headline()
    lines = explain_comparison(tuned.loss, default.loss, loss_name="L_q", min_budget=0.1, max_budget=1.0,
                               easy="too easy")
    assert "wins" not in " ".join(lines) and "no claim either way" in lines[0]


def test_overlapping_intervals_are_within_noise():
    rng = np.random.default_rng(1)
    default = side("default", {"p": rng.exponential(0.2, 40)})
    tuned = side("tuned", {"p": rng.exponential(0.19, 40)}, seed=1)
    cmp = Comparison(tuned, default, 1.0, "L_q")
    assert too_easy(default) is None
    assert cmp.verdict() == "within noise"
    assert "within noise" in cmp.headline()


def test_a_clear_difference_wins_unless_the_run_measured_more_noise():
    rng = np.random.default_rng(2)
    default = side("default", {"p": rng.uniform(0.4, 0.5, 200)})
    tuned = side("tuned", {"p": rng.uniform(0.1, 0.12, 200)})
    cmp = Comparison(tuned, default, 1.0, "L_q")
    assert cmp.verdict() == "wins" and cmp.ratio > 3
    assert "better, beyond the noise" in cmp.headline()
    cmp.spread = 0.9      # repeats of one configuration moved its loss by 90 %
    assert cmp.verdict() == "within noise"


def test_repeat_spread_from_stored_rows():
    rows = [{"status": "SUCCESS", "loss": 1.0, "budget": 2.0, "config": {"planner": "A"}},
            {"status": "SUCCESS", "loss": 1.5, "budget": 2.0, "config": {"planner": "A"}},
            {"status": "SUCCESS", "loss": 0.5, "budget": 2.0, "config": {"planner": "B"}},
            {"status": "SUCCESS", "loss": 9.0, "budget": 0.5, "config": {"planner": "A"}}]
    assert abs(repeat_spread(rows, 2.0) - 0.4) < 1e-12
    assert repeat_spread(rows[2:], 2.0) is None


@pytest.mark.slow
def test_optimize_on_easy_problems_warns_and_claims_no_win(easy_run):
    import json

    run_dir, out = easy_run
    assert "warning: too easy to tune: default RRTConnect solves all 3 problem(s) in <= " in out
    assert "the tuned configuration wins" not in out
    assert "no claim either way" in out
    assert "the winner was sampled uniformly at random" in out and "(random has none)" in out
    saved = json.loads((run_dir / "comparison.json").read_text())
    assert saved["verdict"] == "too easy" and saved["default"]["problems_solved"] == 3


@pytest.mark.slow
def test_measure_default_says_a_set_is_too_easy(easy_run):
    from hyperplan.experiments.difficulty import describe, measure_default
    folder = easy_run[0].parent
    side = measure_default(sorted(str(p) for p in folder.glob("reach*.yaml")))
    assert side.problems == 3 and side.runs == 150 and side.runs_solved == 150
    lines = describe(side)
    assert lines[0].startswith("default RRTConnect: solved 3/3 problems (150/150 runs), median time per problem ")
    assert lines[1].startswith("warning: too easy to tune")


@pytest.mark.slow
def test_plan_notes_too_easy_for_default_rrtconnect_only(easy_run, capsys):
    from hyperplan.cli import main
    problem = str(easy_run[0].parent / "reach1.yaml")
    assert main(["plan", problem, "--time", "0.05"]) == 0
    out = capsys.readouterr().out
    assert " ms, length " in out and "note: too easy to tune" in out
    assert main(["plan", problem, "--time", "0.05", "--param", "range=2"]) == 0
    assert "too easy" not in capsys.readouterr().out


def test_origin_lines_compare_a_model_winner_with_the_best_uniform_sample():
    from hyperplan.commands.optimize import origin_lines
    origin = {"model_based": True, "first_config": False, "configs": 12, "model_configs": 7,
              "best_random": {"config": {"planner": "RRT", "range": 2.0}, "loss": 0.3, "evaluations": 2}}
    lines = origin_lines(origin, {"loss": 0.1, "budget": 4.5}, "bohb")
    assert lines[0] == "  the winner was proposed by the model; 7 of 12 configurations came from the model"
    assert lines[1] == ("  best uniform sample at 4.5 s: RRT, range=2, loss 0.3 (mean of 2); "
                        "random / winner = 3.00")
