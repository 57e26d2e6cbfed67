"""hyperplan portfolio on a tiny real run: greedy selection from run records, real races."""

import dataclasses
import math

import pytest

from hyperplan.cli import main
from hyperplan.errors import UserError
from hyperplan.study.config import load_run
from hyperplan.study.losses import get_loss
from hyperplan.experiments.portfolio import (Estimator, compare_races, load_candidates, race_loss, select,
                                             write_outputs)


@pytest.fixture(scope="module")
def run_dir(tiny_run_copy):
    return tiny_run_copy("portfolio")


def test_candidates_are_the_largest_budget_evaluations(run_dir):
    budget, cands, problems = load_candidates(run_dir)
    assert budget == pytest.approx(0.3) and problems == ["fetch-box-nominal"]
    assert len(cands) == 3          # the promoted one and the two of bracket 0
    for c in cands:
        assert all(0 < t <= 0.3 for t, _, _ in c.samples["fetch-box-nominal"])
    small, cands01, _ = load_candidates(run_dir, 0.1)
    assert small == pytest.approx(0.1) and len(cands01) == 3
    with pytest.raises(UserError, match="no evaluation at that budget"):
        load_candidates(run_dir, 7.0)


def test_single_member_estimate_is_its_own_loss_and_greedy_never_gets_worse(run_dir):
    cfg = load_run(run_dir)
    budget, cands, problems = load_candidates(run_dir)
    est = Estimator(cfg.loss, budget, cands, problems, draws=400, seed=1)
    for c in cands:
        value, _ = est.evaluate(est.draw(c), [c])
        samples = [t for t, _, _ in c.samples["fetch-box-nominal"]]
        if not samples:     # unsolved: exactly t + d^2 (or t + l_max), as logged
            assert value == pytest.approx(c.loss)
        else:               # a bootstrap of its own solve times
            assert min(samples) - 1e-9 <= value <= max(samples) + 1e-9
    sel = select(cfg, run_dir, 3, seed=0)
    losses = [s.estimated_loss for s in sel.steps]
    assert losses == sorted(losses, reverse=True)
    bounds = [s.bound for s in sel.steps]
    assert bounds == sorted(bounds, reverse=True)
    distinct = select(cfg, run_dir, 3, distinct=True)
    assert len({s.added for s in distinct.steps}) == 3
    with pytest.raises(UserError, match="--distinct"):
        select(cfg, run_dir, 4, distinct=True)
    cfg = dataclasses.replace(cfg, loss=get_loss("C_q"))
    with pytest.raises(UserError, match="not a first-solution race"):
        select(cfg, run_dir, 2)


def test_race_loss_of_synthetic_races():
    from hyperplan.experiments.portfolio import RaceResult
    from hyperplan.planning.records import RunRecord
    loss = get_loss("L_q", q=0.5)
    rec = RunRecord("p", 0, "exact", 0.2, 1.0, None, 1.0, 0.0, (), 1)
    rs = [RaceResult("p", i, t, 0, t, rec) for i, t in enumerate([0.1, 0.2, 0.3])]
    assert race_loss(loss, rs, 1.0)[0] == pytest.approx(0.2)
    cut = RunRecord("p", 0, "approximate", 1.0, 1.0, None, 1.0, 0.5, (), 1)
    assert race_loss(loss, [RaceResult("p", 0, None, None, 1.0, cut)], 1.0)[0] == pytest.approx(1.25)


def test_races_first_solution_wins(run_dir, tmp_path):
    cfg = load_run(run_dir)
    sel = select(cfg, run_dir, 2)
    # race an easy configuration so that something solves in 0.3 s even on a busy machine
    easy = [{"planner": "RRTConnect", "range": 2.0}, {"planner": "RRTConnect", "range": 2.0}]
    cmp = compare_races(cfg, easy, cfg.problems, 0.3, races=2, say=lambda s: None)
    assert cmp.size == 2 and cmp.races == 2 and cmp.budget == pytest.approx(0.3)
    assert sum(cmp.wins.values()) <= 2 and set(cmp.wins) <= {1, 2}
    assert cmp.portfolio_loss > 0 and cmp.single_loss > 0 and math.isfinite(cmp.speedup)
    files = write_outputs(sel, tmp_path / "pf", cmp)
    text = files["markdown"].read_text()
    assert "Greedy portfolio" in text and "speedup" in text
    assert "configurations" in files["yaml"].read_text()


def test_cli_selects_and_reports_user_errors(run_dir, tmp_path, capsys):
    assert main(["portfolio", str(run_dir), "--size", "2", "--output", str(tmp_path / "o")]) == 0
    assert "| 2 |" in capsys.readouterr().out
    assert (tmp_path / "o" / "portfolio.yaml").exists()
    assert main(["portfolio", str(run_dir), "--size", "0"]) == 2
    assert main(["portfolio", str(run_dir), "--size", "2", "--time", "9"]) == 2
    assert main(["portfolio", str(tmp_path), "--size", "2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and "--size" in err[0] and "9" in err[1] and "run.yaml" in err[2]
