"""The final re-evaluation says plainly when the tuned configuration loses, and suggests why."""

import math

from hyperplan.baseline import explain_comparison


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
