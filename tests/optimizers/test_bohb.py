import json
import math
import os
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.optimizers import BOHB, Hyperband, Status
from hyperplan.optimizers.space import Categorical, Float, SearchSpace, load

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SPEED = ROOT / "configs" / "spaces" / "speed.yaml"


def toy_loss(job):
    """Deterministic in (config, budget): LBKPIECE1 with range near e is best."""
    c = job.config
    if c["planner"] == "PRM" and job.budget < 3:
        return None, Status.CRASHED
    base = {"RRTConnect": 0.5, "LBKPIECE1": 0.0}.get(c["planner"], 2.0)
    x = math.log(c["range"]) if "range" in c else 3.0
    noise = (zlib.crc32(job.id.encode()) % 1000) / 1000 / job.budget
    return base + (x - 1.0) ** 2 + noise, Status.SUCCESS


def drive(opt, workers=2, order_seed=0):
    events, running = [], []
    order = np.random.default_rng(order_seed)
    while not opt.finished:
        while len(running) < workers:
            job = opt.ask()
            if job is None:
                break
            events.append(["ask", job.id, dict(job.config)])
            running.append(job)
        assert running, "deadlock"
        job = running.pop(int(order.integers(len(running))))
        value, status = toy_loss(job)
        opt.tell(job.id, value, status)
        events.append(["tell", job.id, value, status.value])
    return events


def make(seed, **kw):
    return BOHB(load(SPEED), min_budget=1, max_budget=27, n_iterations=6, seed=seed, **kw)


def run_events(seed):
    """Entry point for the fresh-process test."""
    return drive(make(seed))


def test_model_needs_enough_points_on_a_budget():
    space = load(SPEED)  # 6 dims: min_points_in_model = 7; n_good = 7 and > 6 bad points
    opt = BOHB(space, min_budget=1, max_budget=1, n_iterations=40, seed=0, confirm=1)
    assert opt.min_points_in_model == 7
    for k in range(14):
        assert opt.model_budget() is None
        job = opt.ask()
        assert not job.model_based
        opt.tell(job.id, float(k))
    assert opt.model_budget() == 1.0
    kinds = [opt.ask() for _ in range(26)]
    n_model = sum(j.model_based for j in kinds)
    assert 10 <= n_model <= 24  # about 2/3 (random_fraction = 1/3)


def test_largest_budget_with_a_model_is_used_and_candidates_are_valid():
    opt = make(0, confirm=1)
    drive(opt)
    space = opt.space
    for r in opt.results:
        assert space.validate(r.job.config) == dict(r.job.config)
    assert any(r.job.model_based for r in opt.results)
    counts = {}
    for r in opt.results:
        counts[r.job.budget] = counts.get(r.job.budget, 0) + 1
    with_model = [b for b, n in counts.items() if n >= 14]
    assert opt.model_budget() == max(with_model)


def test_random_fraction_one_is_pure_random_and_zero_always_models():
    a = make(1, random_fraction=1.0, confirm=1)
    drive(a)
    assert not any(r.job.model_based for r in a.results)
    b = BOHB(load(SPEED), min_budget=1, max_budget=1, n_iterations=30, seed=1, random_fraction=0.0, confirm=1)
    for _ in range(30):
        j = b.ask()
        assert j.model_based == (b.model_budget() is not None)
        b.tell(j.id, *toy_loss(j))
    assert sum(r.job.model_based for r in b.results) == 16


def test_model_proposes_near_the_optimum_of_a_toy_function():
    space = SearchSpace([
        Categorical("planner", ["A", "B", "C"], "A"),
        Float("x", 0, 1, 0.5, active_when={"planner": ["A", "B"]}),
        Float("y", 1, 1000, 10, log=True, active_when={"planner": ["B"]}),
    ])

    def f(c):
        if c["planner"] == "C":
            return 3.0
        if c["planner"] == "A":
            return 1.0 + (c["x"] - 0.7) ** 2
        return (c["x"] - 0.2) ** 2 + (math.log10(c["y"]) - 2.0) ** 2

    opt = BOHB(space, min_budget=1, max_budget=1, n_iterations=200, seed=3, random_fraction=0.0)
    for _ in range(80):
        j = opt.ask()
        opt.tell(j.id, f(j.config))
    late = [opt.ask() for _ in range(20)]
    assert all(j.model_based for j in late)
    configs = [j.config for j in late]
    assert sum(c["planner"] == "B" for c in configs) >= 16
    xs = [c["x"] for c in configs if c["planner"] == "B"]
    ys = [math.log10(c["y"]) for c in configs if c["planner"] == "B"]
    assert abs(np.median(xs) - 0.2) < 0.1 and abs(np.median(ys) - 2.0) < 0.3
    rng = np.random.default_rng(0)
    random_losses = [f(space.sample(rng)) for _ in range(200)]
    assert np.mean([f(c) for c in configs]) < 0.2 * np.mean(random_losses)


def test_bohb_beats_its_own_random_picks_during_a_run():
    opt = BOHB(load(SPEED), min_budget=1, max_budget=27, n_iterations=8, seed=4)
    drive(opt)
    firsts = [r for r in opt.results if r.job.rung == 0 and r.job.iteration >= 2]

    def true(r):
        v, s = toy_loss(r.job)
        return v if s is Status.SUCCESS else 10.0

    model = [true(r) for r in firsts if r.job.model_based]
    rand = [true(r) for r in firsts if not r.job.model_based]
    assert len(model) > 10 and len(rand) > 5
    assert np.mean(model) < 0.5 * np.mean(rand)


def test_same_seed_same_jobs_in_process():
    assert drive(make(11)) == drive(make(11))
    assert drive(make(11)) != drive(make(12))


def test_same_seed_same_jobs_in_a_fresh_process():
    code = (f"import json, sys; sys.path.insert(0, {str(HERE)!r}); import test_bohb as t; "
            "print(json.dumps(t.run_events(11)))")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT,
                         check=True, timeout=60)
    fresh = json.loads(out.stdout)
    here = json.loads(json.dumps(run_events(11)))
    assert fresh == here
    # and a fresh optimizer replays the other process's log exactly
    opt = make(11)
    opt.replay([tuple(e) for e in fresh])
    assert opt.finished


@pytest.mark.parametrize("cut", [3, 60, 101])
def test_replay_then_continue_equals_uninterrupted(cut):
    events = drive(make(5), workers=3, order_seed=2)
    resumed = make(5)
    resumed.replay([tuple(e) for e in events[:cut]])
    for e in events[cut:]:
        if e[0] == "ask":
            job = resumed.ask()
            assert (job.id, dict(job.config)) == (e[1], e[2])
        else:
            resumed.tell(*e[1:])
    assert resumed.finished


def test_crashes_count_as_worst_for_the_model():
    space = SearchSpace([Categorical("planner", ["A", "B"], "A"), Float("x", 0, 1, 0.5)])
    opt = BOHB(space, min_budget=1, max_budget=1, n_iterations=100, seed=0, random_fraction=0.0)
    for _ in range(40):
        j = opt.ask()
        if j.config["planner"] == "A":
            opt.tell(j.id, None, Status.CRASHED)
        else:
            opt.tell(j.id, abs(j.config["x"] - 0.5))
    late = [opt.ask().config["planner"] for _ in range(20)]
    assert late.count("B") >= 18


@pytest.mark.parametrize("kwargs, message", [
    (dict(top_n_percent=0), r"top_n_percent must be an integer in \[1, 99\], got 0"),
    (dict(num_samples=0), "num_samples must be a positive integer, got 0"),
    (dict(random_fraction=1.5), r"random_fraction must be a number in \[0.0, 1.0\], got 1.5"),
    (dict(min_bandwidth=0), r"min_bandwidth must be a number in \(0.0, 0.5\], got 0"),
    (dict(bandwidth_factor=-1), r"bandwidth_factor must be a number in \(0.0, inf\], got -1"),
    (dict(min_points_in_model=0), "min_points_in_model must be a positive integer, got 0"),
])
def test_bad_settings_are_user_errors(kwargs, message):
    with pytest.raises(UserError, match=message):
        make(0, **kwargs)


def test_hyperband_and_bohb_share_the_schedule():
    b, h = make(0, confirm=1), Hyperband(load(SPEED), min_budget=1, max_budget=27, n_iterations=6, seed=0, confirm=1)
    assert b.schedule == h.schedule

    def per_rung(opt):
        drive(opt)
        counts = {}
        for r in opt.results:
            counts[(r.job.iteration, r.job.rung, r.job.budget)] = counts.get((r.job.iteration, r.job.rung,
                                                                              r.job.budget), 0) + 1
        return counts

    assert per_rung(b) == per_rung(h)
