import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.optimizers import RandomSearch, Status
from hyperplan.optimizers.space import load

ROOT = Path(__file__).resolve().parents[2]
SPEED = ROOT / "configs" / "spaces" / "speed.yaml"


def make(seed=0, n=30, **kw):
    return RandomSearch(load(SPEED), max_budget=729, n_configs=n, seed=seed, **kw)


def test_issues_n_configs_at_the_max_budget_in_parallel():
    rs = make(n=5, confirm=1)        # the schedule alone (confirmation: test_confirm.py)
    jobs = [rs.ask() for _ in range(5)]
    assert [j.id for j in jobs] == ["0-0-0", "1-0-0", "2-0-0", "3-0-0", "4-0-0"]
    assert all(j.budget == 729.0 and j.rung == 0 for j in jobs)
    assert rs.ask() is None and not rs.finished
    for j in reversed(jobs):
        if j is jobs[0]:
            rs.tell(j.id, None, Status.TIMEOUT)
        else:
            rs.tell(j.id, float(j.iteration))
    assert rs.finished and rs.incumbent().job.id == "1-0-0"


def test_unbounded_never_finishes():
    rs = RandomSearch(load(SPEED), max_budget=1, seed=0)
    for _ in range(50):
        rs.tell(rs.ask().id, 1.0)
    assert not rs.finished and rs.ask() is not None


def test_configs_are_uniform_over_planners_and_valid():
    rs = make(n=1100)
    space = rs.space
    planners = []
    for _ in range(1100):
        j = rs.ask()
        assert space.validate(j.config) == dict(j.config)
        planners.append(j.config["planner"])
    counts = np.array([planners.count(p) for p in space["planner"].choices])
    assert counts.min() > 60  # 100 expected each


def test_seed_reproducibility_and_replay():
    def run(seed):
        rs, events = make(seed, confirm=1), []
        for _ in range(30):
            j = rs.ask()
            events.append(("ask", j.id, dict(j.config)))
            rs.tell(j.id, len(j.config) * 1.0)
            events.append(("tell", j.id, len(j.config) * 1.0, "SUCCESS"))
        return events

    assert run(3) == run(3) and run(3) != run(4)
    events = run(3)
    rs = make(3, confirm=1)
    rs.replay(events[:21])  # ends with an ask: one pending job
    assert [j.id for j in rs.pending_jobs()] == ["10-0-0"]
    assert rs.pending_jobs()[0].config == events[20][2]
    code = ("import json; from hyperplan.optimizers import RandomSearch; from hyperplan.optimizers.space import load; "
            f"rs = RandomSearch(load({str(SPEED)!r}), max_budget=729, n_configs=30, seed=3); "
            "print(json.dumps([rs.ask().config for _ in range(30)]))")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True,
                         timeout=60)
    assert json.loads(out.stdout) == [e[2] for e in events if e[0] == "ask"]


@pytest.mark.parametrize("kwargs, message", [
    (dict(max_budget=0), "max_budget: expected a positive number of seconds, got 0"),
    (dict(max_budget=10, n_configs=0), "n_configs: n_configs must be a positive integer, got 0"),
])
def test_bad_settings(kwargs, message):
    with pytest.raises(UserError, match=message):
        RandomSearch(load(SPEED), seed=0, **kwargs)
