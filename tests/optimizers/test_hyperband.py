import math
import zlib
from pathlib import Path

import numpy as np
import pytest

from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.study.optimize import make_optimizer
from hyperplan.optimizers import Hyperband, Status, hyperband_schedule, num_stages
from hyperplan.optimizers.space import Bool, Categorical, Float, SearchSpace, load
from tests.conftest import ROOT

SPEED = Path(__file__).resolve().parents[2] / "configs" / "spaces" / "speed.yaml"

# Reference tables computed by hand from HpBandSter's formulas (see the
# reference notes): max_SH_iter = floor(log(max/min)/log(eta)) + 1,
# s = max_SH_iter - 1 - (i mod max_SH_iter), n0 = floor(max_SH_iter/(s+1)) * eta^s,
# n_k = max(floor(n0 / eta^k), 1), budgets = the last s+1 of max * eta^-j.
#
# min 1/3, max 729, eta 3: max/min = 2187 = 3^7, so max_SH_iter = 8.
#   s=7: n0 = floor(8/8)*3^7 = 2187 -> 2187 729 243 81 27 9 3 1 at 1/3 1 3 9 27 81 243 729
#   s=6: n0 = floor(8/7)*3^6 = 729  -> 729 243 81 27 9 3 1       at 1 3 9 27 81 243 729
#   s=5: n0 = floor(8/6)*3^5 = 243  -> 243 81 27 9 3 1           at 3 9 27 81 243 729
#   s=4: n0 = floor(8/5)*3^4 = 81   -> 81 27 9 3 1               at 9 27 81 243 729
#   s=3: n0 = floor(8/4)*3^3 = 54   -> 54 18 6 2                 at 27 81 243 729
#   s=2: n0 = floor(8/3)*3^2 = 18   -> 18 6 2                    at 81 243 729
#   s=1: n0 = floor(8/2)*3^1 = 12   -> 12 4                      at 243 729
#   s=0: n0 = floor(8/1)*3^0 = 8    -> 8                         at 729
SCHEDULE_729 = [
    (7, [2187, 729, 243, 81, 27, 9, 3, 1], [1 / 3, 1, 3, 9, 27, 81, 243, 729]),
    (6, [729, 243, 81, 27, 9, 3, 1], [1, 3, 9, 27, 81, 243, 729]),
    (5, [243, 81, 27, 9, 3, 1], [3, 9, 27, 81, 243, 729]),
    (4, [81, 27, 9, 3, 1], [9, 27, 81, 243, 729]),
    (3, [54, 18, 6, 2], [27, 81, 243, 729]),
    (2, [18, 6, 2], [81, 243, 729]),
    (1, [12, 4], [243, 729]),
    (0, [8], [729]),
]
# min 27, max 2187, eta 3: max/min = 81 = 3^4, so max_SH_iter = 5.
#   s=4: n0 = floor(5/5)*81 = 81 -> 81 27 9 3 1 at 27 81 243 729 2187
#   s=3: n0 = floor(5/4)*27 = 27 -> 27 9 3 1    at 81 243 729 2187
#   s=2: n0 = floor(5/3)*9  = 9  -> 9 3 1       at 243 729 2187
#   s=1: n0 = floor(5/2)*3  = 6  -> 6 2         at 729 2187
#   s=0: n0 = floor(5/1)*1  = 5  -> 5           at 2187
SCHEDULE_2187 = [
    (4, [81, 27, 9, 3, 1], [27, 81, 243, 729, 2187]),
    (3, [27, 9, 3, 1], [81, 243, 729, 2187]),
    (2, [9, 3, 1], [243, 729, 2187]),
    (1, [6, 2], [729, 2187]),
    (0, [5], [2187]),
]


def as_table(brackets):
    return [(b.s, list(b.n), list(b.budgets)) for b in brackets]


def check_table(got, want):
    assert [(s, n) for s, n, _ in got] == [(s, n) for s, n, _ in want]
    for (_, _, gb), (_, _, wb) in zip(got, want):
        assert len(gb) == len(wb) and all(math.isclose(a, b, rel_tol=1e-12) for a, b in zip(gb, wb))


def test_schedule_min_one_third_max_729_eta_3():
    assert num_stages(729 / 3 ** 7, 729, 3) == 8
    check_table(as_table(hyperband_schedule(729 / 3 ** 7, 729, 3)), SCHEDULE_729)
    # iterations beyond one round repeat the brackets
    check_table(as_table(hyperband_schedule(1 / 3, 729, 3, n_iterations=10))[8:], SCHEDULE_729[:2])


def test_schedule_min_27_max_2187_eta_3():
    assert num_stages(27, 2187, 3) == 5
    check_table(as_table(hyperband_schedule(27, 2187, 3)), SCHEDULE_2187)


def test_the_2021_setup_from_a_config(tmp_path):
    """``budgets: {max: 729, iterations: 7}`` with 7 brackets is the 2021 code's schedule."""
    (tmp_path / "c.yaml").write_text(
        f"problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]\nloss: L_q\n"
        "budgets: {max: 729, iterations: 7}\noptimizer: {name: hyperband, brackets: 7}\n")
    cfg = load_config(tmp_path / "c.yaml")
    hb = make_optimizer(cfg, load(SPEED))
    assert math.isclose(hb.min_budget, 1 / 3) and hb.n_iterations == 7 and hb.stages == 8
    check_table(as_table(hb.schedule), SCHEDULE_729[:7])
    assert math.isclose(hb.total_budget, 34992)  # the 2021 code's "~35,000 planner-seconds"
    assert hb.total_jobs == sum(sum(b.n) for b in hb.schedule)


@pytest.mark.parametrize("kwargs, message", [
    (dict(min_budget=0, max_budget=9), "min_budget: expected a positive number of seconds, got 0"),
    (dict(min_budget=10, max_budget=9), "min_budget: min_budget 10 is greater than max_budget 9"),
    (dict(min_budget=1, max_budget=9, eta=1), "eta: eta must be an integer >= 2, got 1"),
    (dict(min_budget=1, max_budget=9, eta=2.5), "eta: eta must be an integer >= 2, got 2.5"),
    (dict(min_budget=1, max_budget=9, n_iterations=0), "n_iterations: n_iterations must be a positive integer"),
    (dict(min_budget=1, max_budget=9, seed=-1), "seed: seed must be a non-negative integer, got -1"),
])
def test_bad_settings_are_user_errors(kwargs, message):
    kwargs = {"seed": 0, **kwargs}
    with pytest.raises(UserError, match=message):
        Hyperband(load(SPEED), **kwargs)


# --- a simulated driver ------------------------------------------------------

def toy_loss(job):
    """Deterministic in (config, budget); PRM crashes on small budgets."""
    c = job.config
    if c["planner"] == "PRM" and job.budget < 3:
        return None, Status.CRASHED
    base = {"RRTConnect": 0.0, "LBKPIECE1": -0.5}.get(c["planner"], 2.0)
    x = math.log(c["range"]) if "range" in c else 3.0
    noise = (zlib.crc32(job.id.encode()) % 1000) / 1000 / job.budget
    return base + (x - 1.0) ** 2 + noise, Status.SUCCESS


def drive(opt, workers=3, order_seed=0, loss=toy_loss, max_steps=100_000):
    """Run ``opt`` to the end with ``workers`` parallel slots finishing in random order."""
    events, running = [], []
    order = np.random.default_rng(order_seed)
    for _ in range(max_steps):
        if opt.finished:
            return events
        while len(running) < workers:
            job = opt.ask()
            if job is None:
                break
            events.append(("ask", job.id, dict(job.config)))
            running.append(job)
        assert running, "deadlock: nothing running and nothing to ask"
        job = running.pop(int(order.integers(len(running))))
        value, status = loss(job)
        opt.tell(job.id, value, status)
        events.append(("tell", job.id, value, status.value))
    raise AssertionError("did not finish")


def small(seed=0, **kw):
    return Hyperband(load(SPEED), min_budget=1, max_budget=27, seed=seed, **kw)


def test_full_run_issues_exactly_the_schedule():
    hb = small(confirm=1)      # HpBandSter's schedule exactly (confirmation adds repeats: test_confirm.py)
    events = drive(hb, workers=4)
    asks = [e for e in events if e[0] == "ask"]
    expected = sum(sum(b.n) for b in hb.schedule)
    assert len(asks) == expected == 40 + 13 + 8 + 4  # 27 9 3 1 | 9 3 1 | 6 2 | 4
    assert hb.finished and not hb.pending_jobs() and hb.ask() is None
    for it, bracket in enumerate(hb.schedule):
        for k, n in enumerate(bracket.n):
            jobs = [r.job for r in hb.results if r.job.iteration == it and r.job.rung == k]
            assert len(jobs) == n and {j.budget for j in jobs} == {bracket.budgets[k]}
            assert all(j.id == f"{it}-{j.config_index}-{k}" and j.bracket == bracket.s for j in jobs)


def test_promotion_keeps_the_best_with_failures_last_and_ties_by_index():
    space = SearchSpace([Categorical("planner", ["A", "B"], "A"), Float("x", 0, 1, 0.5)])
    hb = Hyperband(space, min_budget=1, max_budget=9, n_iterations=1, seed=0)
    jobs = [hb.ask() for _ in range(9)]
    assert hb.ask() is None  # rung 0 of the only iteration is out; nothing else may start
    losses = [5.0, None, 1.0, 3.0, 1.0, None, 0.5, 7.0, 2.0]
    for j, v in zip(jobs, losses):
        hb.tell(j.id, v, Status.SUCCESS if v is not None else Status.TIMEOUT)
    promoted = [hb.ask() for _ in range(3)]
    assert [j.id for j in promoted] == ["0-2-1", "0-4-1", "0-6-1"]  # 1.0 (c2), 1.0 (c4), 0.5 (c6)
    assert [j.config for j in promoted] == [jobs[i].config for i in (2, 4, 6)]
    assert all(j.budget == 3.0 for j in promoted)
    for j, v in zip(promoted, [4.0, 4.0, 9.0]):
        hb.tell(j.id, v)
    last = hb.ask()
    assert last.id == "0-2-2" and last.budget == 9.0  # tie 4.0/4.0 goes to the lower index
    hb.tell(last.id, None, "CRASHED")
    assert hb.finished


def test_all_failures_still_promote_deterministically():
    space = SearchSpace([Float("x", 0, 1, 0.5)])
    hb = Hyperband(space, min_budget=1, max_budget=9, n_iterations=1, seed=0)
    for _ in range(9):
        hb.tell(hb.ask().id, None, Status.MEMOUT)
    assert [hb.ask().id for _ in range(3)] == ["0-0-1", "0-1-1", "0-2-1"]


def test_asynchronous_issue_takes_oldest_iteration_then_starts_new_ones():
    space = SearchSpace([Float("x", 0, 1, 0.5)])
    hb = Hyperband(space, min_budget=1, max_budget=9, n_iterations=2, seed=0)
    first = [hb.ask() for _ in range(9)]
    assert {j.iteration for j in first} == {0}
    second = [hb.ask() for _ in range(3)]  # iteration 0 waits for its rung: start iteration 1
    assert [j.id for j in second] == ["1-0-0", "1-1-0", "1-2-0"] and {j.budget for j in second} == {3.0}
    assert hb.ask() is None  # both wait and the iterations are exhausted
    for j in reversed(first):  # any order
        hb.tell(j.id, j.config["x"])
    nxt = hb.ask()
    assert nxt.iteration == 0 and nxt.rung == 1  # the oldest iteration comes first
    assert [p.id for p in hb.pending_jobs()] == ["1-0-0", "1-1-0", "1-2-0", nxt.id]


def test_same_seed_same_jobs_other_seed_other_jobs():
    a, b, c = drive(small(seed=5)), drive(small(seed=5)), drive(small(seed=6))
    assert a == b
    assert a != c


def test_tell_misuse_is_a_bug():
    hb = small()
    job = hb.ask()
    with pytest.raises(ValueError, match="unknown job 'nope'"):
        hb.tell("nope", 1.0)
    with pytest.raises(ValueError, match="a SUCCESS needs a finite loss, got nan"):
        hb.tell(job.id, float("nan"))
    with pytest.raises(ValueError, match="'BROKEN' is not a valid Status"):
        hb.tell(job.id, 1.0, "BROKEN")
    hb.tell(job.id, 1.0)
    with pytest.raises(ValueError, match="already told"):
        hb.tell(job.id, 1.0)


# --- replay / resume ----------------------------------------------------------

@pytest.mark.parametrize("cut", [0, 1, 7, 40, 77, 100, 129])
def test_replayed_optimizer_continues_exactly_like_the_uninterrupted_one(cut):
    events = drive(small(seed=3), workers=3, order_seed=1)
    repeats = [e for e in events if "-r" in e[1]]
    assert repeats and len(events) - len(repeats) == 130     # 65 jobs asked and told, and the repeats
    reference = small(seed=3)
    for e in events[:cut]:
        if e[0] == "ask":
            reference.ask()
        else:
            reference.tell(*e[1:])
    resumed = small(seed=3)
    resumed.replay(events[:cut])
    assert [j.id for j in resumed.pending_jobs()] == [j.id for j in reference.pending_jobs()]
    assert resumed.results == reference.results
    # the rest of the log is reproduced exactly: same jobs, same configs
    for e in events[cut:]:
        if e[0] == "ask":
            job = resumed.ask()
            assert (job.id, dict(job.config)) == (e[1], e[2])
        else:
            resumed.tell(*e[1:])
    assert resumed.finished


def test_sequential_resume_reruns_pending_and_reproduces_the_whole_run():
    full = drive(small(seed=9), workers=1)
    for cut in (1, 15, 31):  # cut right after an ask: that job is pending
        assert full[cut - 1][0] == "ask"
        opt = small(seed=9)
        opt.replay(full[:cut])
        (pending,) = opt.pending_jobs()
        assert pending.id == full[cut - 1][1]
        value, status = toy_loss(pending)
        opt.tell(pending.id, value, status)
        rest = [("tell", pending.id, value, status.value)] + drive(opt, workers=1)
        assert full[:cut] + rest == full


def test_replay_mismatch_says_so():
    events = drive(small(seed=3), workers=2)
    with pytest.raises(UserError, match=r"resume: event 0: job 0-0-0 was logged with config .* but re-issued "
                                        r"with .*; the search space, seed or optimizer settings differ"):
        small(seed=4).replay(events)
    bad = list(events)
    bad[0] = ("ask", "0-5-0")
    with pytest.raises(UserError, match="the log has job 0-5-0 but the optimizer re-issued job 0-0-0"):
        small(seed=3).replay(bad)
    with pytest.raises(UserError, match="tells job 0-0-0, which was not asked before"):
        small(seed=3).replay([("tell", "0-0-0", 1.0, "SUCCESS")])
    with pytest.raises(UserError, match="the log asks job 99-0-0 .* has no job to issue"):
        small(seed=3).replay(events + [("ask", "99-0-0")])
    opt = small(seed=3)
    opt.ask()
    with pytest.raises(ValueError, match="needs a fresh optimizer"):
        opt.replay(events)


def test_ids_without_configs_are_enough_to_replay():
    events = drive(small(seed=2), workers=2)
    slim = [e[:2] if e[0] == "ask" else e for e in events]
    opt = small(seed=2)
    opt.replay(slim)
    assert opt.finished and opt.incumbent() == small_incumbent(events)


def small_incumbent(events):
    opt = small(seed=2)
    opt.replay(events)
    return opt.incumbent()


def test_incumbent_is_best_on_largest_budget():
    space = SearchSpace([Bool("b", True)])
    hb = Hyperband(space, min_budget=1, max_budget=3, n_iterations=1, seed=0, confirm=1)
    jobs = [hb.ask() for _ in range(3)]
    for j, v in zip(jobs, [1.0, 0.1, 2.0]):
        hb.tell(j.id, v)
    assert hb.incumbent().job.id == "0-1-0"
    top = hb.ask()
    hb.tell(top.id, 5.0)  # worse, but on the larger budget
    assert hb.incumbent().job.id == "0-1-1" and hb.finished


def test_jobs_carry_their_own_copy_of_the_config():
    space = SearchSpace([Float("x", 0, 1, 0.5)])
    hb = Hyperband(space, min_budget=1, max_budget=3, n_iterations=1, seed=0)
    jobs = [hb.ask() for _ in range(3)]
    x = [j.config["x"] for j in jobs]
    for j in jobs:
        hb.tell(j.id, j.config["x"])
        j.config["x"] = 99.0  # a driver scribbling on its copy changes nothing
    assert hb.ask().config == {"x": min(x)}
