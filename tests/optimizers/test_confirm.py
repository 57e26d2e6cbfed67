"""Confirmation (optimizers.base): repeats at the largest budget before a configuration is the incumbent."""

import math

import pytest

from hyperplan.errors import UserError
from hyperplan.optimizers import BOHB, Hyperband, RandomSearch
from hyperplan.optimizers.incumbent import select_incumbent
from hyperplan.optimizers.space import Categorical, Float, SearchSpace
from hyperplan.storage.store import open_study

SPACE = SearchSpace([Categorical("planner", ["RRT"], "RRT"), Float("range", 0.1, 10.0, 1.0)])


def ask_tell(opt, losses):
    """Ask jobs one at a time; the n-th told job gets losses[n] (None: CRASHED). Returns the jobs."""
    jobs = []
    for loss in losses:
        job = opt.ask()
        jobs.append(job)
        opt.tell(job.id, loss, "SUCCESS" if loss is not None else "CRASHED")
    return jobs


def test_a_lucky_first_loss_is_repeated_and_loses_on_its_mean():
    opt = RandomSearch(SPACE, max_budget=1.0, n_configs=3, seed=0, confirm=2)
    # A: 1.0, then its repeat (nothing to race yet) 1.0; B: 0.5 beats A, repeated: 5.0; C: 2.0, not repeated
    a, a_r, b, b_r, c = ask_tell(opt, [1.0, 1.0, 0.5, 5.0, 2.0])
    assert a_r.id == f"{a.id}-r1" and dict(a_r.config) == dict(a.config) and a_r.budget == 1.0
    assert b_r.id == f"{b.id}-r1" and dict(b_r.config) == dict(b.config)
    assert "-r" not in c.id
    assert opt.ask() is None and opt.finished
    assert opt.incumbent().job.id == a.id          # mean 1.0 over 2 beats B's 2.75
    plain = RandomSearch(SPACE, max_budget=1.0, n_configs=3, seed=0, confirm=1)
    ask_tell(plain, [1.0, 0.5, 2.0])
    assert plain.incumbent().job.id == b.id        # without confirmation: B's lucky 0.5


def test_a_failed_repeat_counts_as_infinite():
    opt = RandomSearch(SPACE, max_budget=1.0, n_configs=2, seed=0, confirm=2)
    a, a_r, b, b_r = ask_tell(opt, [1.0, 1.2, 0.5, None])
    assert b_r.id == f"{b.id}-r1"
    assert opt.incumbent().job.id == a.id


def test_unconfirmed_configurations_compete_while_none_is_confirmed():
    assert select_incumbent([("x", {"p": 1}, 1.0, 0.7), ("y", {"p": 2}, 1.0, 0.4)], confirm=3)[0] == "y"
    ev = [("x", {"p": 1}, 1.0, 0.7), ("x2", {"p": 1}, 1.0, 0.7), ("y", {"p": 2}, 1.0, 0.4)]
    assert select_incumbent(ev, confirm=2) == ("x", 0.7, 2)
    assert select_incumbent(ev + [("z", {"p": 3}, 0.5, 0.1)], confirm=2)[0] == "x"   # smaller budget
    assert select_incumbent([("x", {"p": 1}, 1.0, math.inf)], confirm=2) is None
    # every configuration at the largest budget failed once: the next budget down decides
    failed = [("x", {"p": 1}, 1.0, 0.2), ("x2", {"p": 1}, 1.0, math.inf), ("z", {"p": 3}, 0.5, 0.1)]
    assert select_incumbent(failed, confirm=2) == ("z", 0.1, 1)


def test_hyperband_schedule_never_sees_the_repeats():
    opt = Hyperband(SPACE, min_budget=1.0, max_budget=9.0, eta=3, seed=3, confirm=2)
    n = 0
    while not opt.finished:
        job = opt.ask()
        assert job is not None
        opt.tell(job.id, float(job.config["range"]) / job.budget)    # deterministic in the config
        n += 1
    repeats = [r for r in opt.results if "-r" in r.job.id]
    assert repeats and all(r.job.budget == 9.0 for r in repeats)
    assert n == opt.total_jobs + len(repeats)
    inc = opt.incumbent()
    top = [r for r in opt.results if r.job.budget == 9.0 and dict(r.job.config) == dict(inc.job.config)]
    assert len(top) == 2


def test_replay_reissues_the_repeats():
    def run(opt, n):
        events = []
        for k in range(n):
            job = opt.ask()
            events.append(("ask", job.id, dict(job.config)))
            loss = 0.1 * (k % 7) + job.config["range"] / 10
            opt.tell(job.id, loss)
            events.append(("tell", job.id, loss, "SUCCESS"))
        return events

    kw = dict(min_budget=1.0, max_budget=9.0, eta=3, seed=5, confirm=2, n_iterations=4)
    first = BOHB(SPACE, **kw)
    events = run(first, 22)
    assert any("-r" in e[1] for e in events)
    again = BOHB(SPACE, **kw)
    again.replay(events)
    assert again.incumbent().job.id == first.incumbent().job.id
    assert again.ask().id == first.ask().id


def test_confirm_is_checked():
    with pytest.raises(UserError, match="confirm"):
        RandomSearch(SPACE, max_budget=1.0, seed=0, confirm=0)
    with pytest.raises(UserError, match="confirm"):
        Hyperband(SPACE, min_budget=1.0, max_budget=9.0, seed=0, confirm=True)


def test_store_best_is_the_confirmed_incumbent(tmp_path):
    config = {"loss": {"name": "L_q", "q": 0.7}, "optimizer": {"name": "random", "seed": 0, "confirm": 2}}
    s = open_study(tmp_path, config, ["loss", "optimizer"])
    for job_id, cfg, loss in [("0-0-0", {"planner": "RRT", "range": 1.0}, 1.0),
                              ("0-0-0-r1", {"planner": "RRT", "range": 1.0}, 1.0),
                              ("1-0-0", {"planner": "RRT", "range": 2.0}, 0.5),
                              ("1-0-0-r1", {"planner": "RRT", "range": 2.0}, None)]:
        s.log_ask(job_id, cfg, 1.0, 0, 0, 0)
        s.log_result(job_id, "SUCCESS" if loss is not None else "TIMEOUT", loss)
    best = s.best()
    assert best["job_id"] == "0-0-0" and best["loss"] == 1.0 and best["evaluations"] == 2
    assert s.best(budget=1.0)["job_id"] == "1-0-0"             # at a given budget: the best single loss
    s.close()
