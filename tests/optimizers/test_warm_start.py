"""Warm start: reading earlier stores, budget mapping, best-first, bad input, replay."""

import json
import math

import numpy as np
import pytest

from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.optimizers import BOHB
from hyperplan.optimizers.warm_start import WarmStart, from_results, load_runs, map_budget, snapshot
from hyperplan.optimizers.space import load
from hyperplan.storage.store import open_study, open_store
from tests.conftest import ROOT

SPEED = ROOT / "configs" / "spaces" / "speed.yaml"
LOSS = {"name": "L_q", "q": 0.7, "l_max": 100.0}


def old_run(path, rows, loss=LOSS):
    """A real store with the given (config, budget, status, loss) results."""
    store = open_study(path, {"loss": loss, "space": {}}, ["loss"])
    for i, (config, budget, status, value) in enumerate(rows):
        store.log_ask(f"0-{i}-0", config, budget)
        store.log_result(f"0-{i}-0", status, value)
    store.close()
    return path


def rows(seed=0, n=40, budgets=(1.0, 3.0, 9.0)):
    """Results of random speed-space configurations: LBKPIECE1 with range near e is best."""
    space = load(SPEED)
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        c = space.sample(rng)
        b = budgets[i % len(budgets)]
        value = (0.0 if c["planner"] == "LBKPIECE1" else 2.0) + (math.log(c.get("range", 20)) - 1) ** 2
        out.append((c, b, "SUCCESS" if i % 7 else "CRASHED", value / b if i % 7 else None))
    return out


def test_budget_mapping_by_position_from_the_top():
    assert map_budget(9.0, [1, 3, 9], [0.5, 1.5, 4.5]) == 4.5
    assert map_budget(3.0, [1, 3, 9], [0.5, 1.5, 4.5]) == 1.5
    assert map_budget(1.0, [1, 3, 9, 27], [0.5, 1.5]) == 0.5   # below the new ladder: its smallest
    assert map_budget(27.0, [1, 3, 9, 27], [0.5, 1.5]) == 1.5


def test_observations_and_best_first(tmp_path):
    data = rows()
    run = old_run(tmp_path / "old", data)
    warm = load_runs([run], load(SPEED), LOSS, [0.5, 1.5, 4.5], say=lambda s: None)
    assert len(warm.observations) == len(data)
    assert {b for _, _, b, _ in warm.observations} == {0.5, 1.5, 4.5}
    assert sum(math.isinf(v) for *_, v in warm.observations) == sum(r[2] != "SUCCESS" for r in data)
    top = sorted((r[3], i) for i, r in enumerate(data) if r[1] == 9.0 and r[2] == "SUCCESS")[:3]
    assert list(warm.first) == [data[i][0] for _, i in top]
    # the BOHB run tries them first, and has a model from its first ask
    opt = BOHB(load(SPEED), min_budget=0.5, max_budget=4.5, n_iterations=3, seed=0, warm_start=warm)
    assert opt.model_budget() is not None
    jobs = [opt.ask() for _ in range(3)]
    assert [j.config for j in jobs] == list(warm.first)


def test_planners_not_in_the_new_space_are_skipped_with_a_note(tmp_path):
    data = rows()
    run = old_run(tmp_path / "old", data)
    space, removed = load(SPEED).restrict("planner", ["RRT", "RRTConnect", "LBKPIECE1"])
    notes = []
    warm = load_runs([run], space, LOSS, [1.0, 3.0, 9.0], say=notes.append)
    assert all(c["planner"] in ("RRT", "RRTConnect", "LBKPIECE1") for _, c, _, _ in warm.observations)
    assert len(notes) == 1 and "skipped" in notes[0] and "PRM" in notes[0]


def test_bad_input_is_one_line_naming_the_field(tmp_path):
    with pytest.raises(UserError, match=r"optimizer\.warm_start: .*no such run directory") as err:
        load_runs([tmp_path / "missing"], load(SPEED), LOSS, [1.0])
    assert "\n" not in str(err.value)
    (tmp_path / "empty").mkdir()
    with pytest.raises(UserError, match=r"optimizer\.warm_start: .*no results store"):
        load_runs([tmp_path / "empty"], load(SPEED), LOSS, [1.0])
    run = old_run(tmp_path / "dq", rows(), loss={"name": "D_q", "q": 0.7, "l_max": 100.0})
    with pytest.raises(UserError, match=r"optimizer\.warm_start: .*used loss D_q\(q=0\.7, l_max=100\.0\), "
                                        r"this one uses L_q"):
        load_runs([run], load(SPEED), LOSS, [1.0])


def test_run_config_field(tmp_path):
    cfg = tmp_path / "c.yaml"
    body = (f"problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]\nloss: L_q\n"
            "budgets: {min: 1, max: 9}\n")
    cfg.write_text(body + "optimizer: {warm_start: [nowhere]}\n")
    with pytest.raises(UserError, match=r"c\.yaml: optimizer\.warm_start: run directory 'nowhere' not found"):
        load_config(cfg)
    cfg.write_text(body + "optimizer: {name: hyperband, warm_start: [nowhere]}\n")
    with pytest.raises(UserError, match=r"optimizer\.warm_start: is for the bohb optimizer"):
        load_config(cfg)
    old_run(tmp_path / "old", rows())
    cfg.write_text(body + "optimizer: {warm_start: old}\n")
    rc = load_config(cfg)
    assert rc.warm_start == [str(tmp_path / "old")]
    assert rc.fingerprint_dict()["optimizer"]["warm_start"] == ["old"]
    assert rc.warm_start_first == 3 and "warm_start_first" not in rc.fingerprint_dict()["optimizer"]
    cfg.write_text(body + "optimizer: {warm_start: old, warm_start_first: 0}\n")
    rc = load_config(cfg)
    assert rc.warm_start_first == 0 and rc.fingerprint_dict()["optimizer"]["warm_start_first"] == 0
    cfg.write_text(body + "optimizer: {warm_start: old, warm_start_first: -1}\n")
    with pytest.raises(UserError, match=r"c\.yaml: optimizer\.warm_start_first: .*>= 0"):
        load_config(cfg)
    cfg.write_text(body + "optimizer: {warm_start_first: 1}\n")
    with pytest.raises(UserError, match=r"optimizer\.warm_start_first: needs optimizer\.warm_start"):
        load_config(cfg)
    cfg.write_text(body + "optimizer: {warm_trust_early: false}\n")
    with pytest.raises(UserError, match=r"c\.yaml: optimizer\.warm_trust_early: needs optimizer\.warm_start"):
        load_config(cfg)
    cfg.write_text(body)
    assert "warm_start" not in load_config(cfg).fingerprint_dict()["optimizer"]   # old fingerprints unchanged


def test_with_first_zero_the_earlier_run_only_feeds_the_model(tmp_path):
    run = old_run(tmp_path / "old", rows())
    warm = load_runs([run], load(SPEED), LOSS, [0.5, 1.5, 4.5], first=0, say=lambda s: None)
    assert warm.first == () and len(warm.observations) == len(rows())
    opt = BOHB(load(SPEED), min_budget=0.5, max_budget=4.5, n_iterations=3, seed=0, warm_start=warm)
    assert opt.model_budget() is not None
    # no earlier configuration is tried as such: the first jobs are the model's picks and random draws
    best = load_runs([run], load(SPEED), LOSS, [0.5, 1.5, 4.5], say=lambda s: None).first
    jobs = [opt.ask() for _ in range(9)]
    assert not any(j.config in best for j in jobs)
    assert any(j.model_based for j in jobs) and not all(j.model_based for j in jobs)


def events_of(opt, n, loss):
    out = []
    for _ in range(n):
        job = opt.ask()
        value = loss(job)
        opt.tell(job.id, value)
        out += [("ask", job.id, dict(job.config)), ("tell", job.id, value, "SUCCESS")]
    return out


def toy(job):
    c = job.config
    return (0.0 if c["planner"] == "LBKPIECE1" else 1.0) + (math.log(c.get("range", 20)) - 1) ** 2 + 1 / job.budget


def test_snapshot_makes_a_resumed_warm_run_replay_identically(tmp_path):
    old = old_run(tmp_path / "old", rows())
    out = tmp_path / "new"
    out.mkdir()
    space = load(SPEED)
    warm = snapshot(out, True, lambda: load_runs([old], space, LOSS, [1.0, 3.0, 9.0], say=lambda s: None))
    opt = BOHB(space, min_budget=1, max_budget=9, n_iterations=6, seed=4, warm_start=warm)
    events = events_of(opt, 20, toy)
    # the earlier run goes on after the new one started: the resumed run must not see that
    with open_study(old, {"loss": LOSS, "space": {}}, ["loss"]) as s:
        s.log_ask("9-9-9", {"planner": "RRT", "range": 3.0, "intermediate_states": True, "goal_bias": 0.5}, 9.0)
        s.log_result("9-9-9", "SUCCESS", -5.0)
    again = snapshot(out, False, lambda: pytest.fail("a resumed run must not re-read the earlier runs"))
    assert again == warm
    resumed = BOHB(space, min_budget=1, max_budget=9, n_iterations=6, seed=4, warm_start=again)
    resumed.replay(events)
    fresh = BOHB(space, min_budget=1, max_budget=9, n_iterations=6, seed=4, warm_start=warm)
    fresh.replay(events)
    assert [resumed.ask().config for _ in range(5)] == [fresh.ask().config for _ in range(5)]
    with pytest.raises(UserError, match="warm_start.json is missing"):
        snapshot(tmp_path / "elsewhere", False, lambda: warm)


def test_warm_start_round_trips_through_json():
    warm = WarmStart(((0, {"planner": "RRT"}, 1.0, math.inf), (1, {"planner": "PRM"}, 3.0, 0.5)),
                     ({"planner": "PRM"},))
    assert WarmStart.from_dict(json.loads(json.dumps(warm.to_dict()))) == warm


def test_related_warm_start_finds_the_good_planner_sooner(tmp_path):
    """Warm from a run on the same toy problem: the first bracket is better than cold, over 10 seeds."""
    space = load(SPEED)
    data = []
    rng = np.random.default_rng(5)
    for _ in range(60):
        c = space.sample(rng)
        data.append((c, 9.0, "SUCCESS", toy(type("J", (), {"config": c, "budget": 9.0}))))
    warm = load_runs([old_run(tmp_path / "old", data)], space, LOSS, [1.0, 3.0, 9.0], say=lambda s: None)

    def first_bracket_best(w, seed):
        opt = BOHB(space, min_budget=1, max_budget=9, n_iterations=1, seed=seed, warm_start=w)
        return min(v for *_, v, _ in events_of(opt, 9, toy)[1::2])

    cold = [first_bracket_best(None, s) for s in range(10)]
    hot = [first_bracket_best(warm, s) for s in range(10)]
    assert np.mean(hot) < np.mean(cold) and np.median(hot) < np.median(cold)


def test_resume_reads_the_store_as_left(tmp_path):
    run = old_run(tmp_path / "old", rows(n=5))
    with open_store(run) as s:
        assert len(s.results()) == 5


def test_a_warm_run_end_to_end_resumes_identically(tmp_path, tiny_run_copy):
    """Real planning: a tiny earlier run, then a warm BOHB run stopped after 3 evaluations and resumed."""
    from hyperplan.study.optimize import run_optimization
    old = tiny_run_copy("warm-old")
    cfg = tmp_path / "warm.yaml"
    cfg.write_text(f"""
problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]
loss: L_q
budgets: {{min: 0.1, max: 0.3, eta: 3}}
optimizer: {{name: bohb, seed: 1, brackets: 2, warm_start: [{old}]}}
space: speed.yaml
engine: python
workers: 1
output: new
""")
    run_optimization(load_config(cfg), say=lambda s: None, max_evaluations=3)
    snap = json.loads((tmp_path / "new" / "warm_start.json").read_text())
    with open_store(old) as s:
        best = s.best()
    assert snap["first"][0] == best["config"]
    with open_store(tmp_path / "new") as s:
        first = s.results(include_records=False)[0]["config"]
    assert first == best["config"]                      # the earlier run's best is tried first
    summary = run_optimization(load_config(cfg), say=lambda s: None)   # resume: replays, then finishes
    assert summary["finished"]
    with open_store(tmp_path / "new") as s:
        assert len([r for r in s.results(include_records=False) if "-r" not in r["job_id"]]) == 6


def test_best_first_ranks_by_the_mean_over_confirmation_repeats():
    space = load(ROOT / "configs" / "spaces" / "speed.yaml")
    lucky = {"planner": "RRTConnect", "range": 1.0, "intermediate_states": False}
    steady = {"planner": "RRTConnect", "range": 2.0, "intermediate_states": False}
    rows = [(lucky, 4.5, "SUCCESS", 0.1), (lucky, 4.5, "TIMEOUT", None),     # its repeat failed
            (steady, 4.5, "SUCCESS", 0.5), (steady, 4.5, "SUCCESS", 0.6)]
    warm = from_results([("old", rows)], space, [0.5, 1.5, 4.5], say=lambda s: None)
    assert warm.first == (space.validate(steady),)                # the failed one never comes first
    assert len(warm.observations) == 4                            # the model still sees every draw


def test_a_cautious_start_uses_the_earlier_model_only_after_it_passes_the_check(tmp_path):
    run = old_run(tmp_path / "old", rows())
    warm = load_runs([run], load(SPEED), LOSS, [0.5, 1.5, 4.5], first=0, say=lambda s: None)
    kw = dict(min_budget=0.5, max_budget=4.5, n_iterations=3, seed=0, warm_start=warm)
    assert BOHB(load(SPEED), **kw).model_budget()[0] == "warm"        # trusted before the check
    cautious = BOHB(load(SPEED), warm_trust_early=False, **kw)
    assert cautious.model_budget() is None
    assert not any(cautious.ask().model_based for _ in range(5))
    with pytest.raises(UserError, match="warm_trust_early must be true or false"):
        BOHB(load(SPEED), warm_trust_early="no", **kw)
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]\nloss: L_q\n"
                   "budgets: {min: 1, max: 9}\noptimizer: {warm_start: old, warm_start_first: 0, "
                   "warm_trust_early: false}\n")
    assert load_config(cfg).bohb == {"warm_trust_early": False}
