import dataclasses

import pytest

from hyperplan.study.config import RUN_CONFIG, load_config, load_run, write_run_config
from hyperplan.errors import UserError
from tests.conftest import ROOT

BASE = f"""
problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]
loss: L_q
budgets: {{min: 0.1, max: 0.9, eta: 3}}
"""


def cfg(tmp_path, extra=""):
    p = tmp_path / "c.yaml"
    p.write_text(BASE + extra)
    return p


def test_defaults(tmp_path):
    c = load_config(cfg(tmp_path))
    assert c.optimizer == "bohb" and c.eta == 3 and c.loss.q == 0.7
    assert c.min_budget == 0.1 and c.max_budget == 0.9
    assert "RRTConnect" in c.space.parameters[c.space.names.index("planner")].choices


@pytest.mark.parametrize("budgets, min_budget, brackets", [
    ("{max: 729, iterations: 7}", 1 / 3, 7),          # the 2021 speed runs
    ("{max: 2187, iterations: 4}", 27, 4),            # the 2021 convergence runs
])
def test_iterations_are_hpbandsters_n_iterations(tmp_path, budgets, min_budget, brackets):
    from hyperplan.study.optimize import make_optimizer
    p = tmp_path / "c.yaml"
    p.write_text(BASE.replace("{min: 0.1, max: 0.9, eta: 3}", budgets))
    c = load_config(p)
    assert c.min_budget == pytest.approx(min_budget) and c.brackets == brackets
    for name in ("hyperband", "bohb"):
        opt = make_optimizer(dataclasses.replace(c, optimizer=name), c.space)
        # HpBandSter: max_SH_iter = 8 (5) budgets, iterations 0..n-1 run brackets s = 7..1 (4..1);
        # every rung of a bracket costs n_k * b_k = 729 (2187) when the bracket's s+1 divides 8 (5) ...
        assert len(opt.schedule) == brackets and [b.s for b in opt.schedule] == list(range(brackets, 0, -1))
        # ... 34,992 budget-seconds per problem for both, as the 2021 code's schedule (not 40,824)
        assert opt.total_budget == pytest.approx(34992)
    p.write_text(BASE.replace("{min: 0.1, max: 0.9, eta: 3}", budgets)
                 + "optimizer: {name: hyperband, brackets: 2}\n")
    assert load_config(p).brackets == 2       # an explicit brackets wins


@pytest.mark.parametrize("extra, message", [
    ("colour: red\n", r"c.yaml: unknown field\(s\) colour; expected one of"),
    ("workers: 0\n", r"c.yaml: workers: expected an integer >= 1, got 0"),
    ("engine: gpu\n", r"c.yaml: engine: 'gpu' is not one of auto, python, native"),
    ("optimizer: {name: smac}\n", r"c.yaml: optimizer.name: 'smac' is not one of bohb, hyperband, random"),
    ("optimizer: {name: random, top_n_percent: 10}\n", r"optimizer.top_n_percent: is a BOHB setting"),
    ("space: nowhere.yaml\n", r"c.yaml: space: space file 'nowhere.yaml' not found"),
    ("validate_paths: yes please\n", r"c.yaml: validate_paths: expected true, false or \{factor: N\}"),
    ("validate_paths: {factor: 0.5}\n", r"c.yaml: validate_paths.factor: expected a number >= 1"),
    ("validate_paths: {step: 2}\n", r"c.yaml: validate_paths: unknown field\(s\) step"),
    ("optimizer: {confirm: 0}\n", r"c.yaml: optimizer.confirm: expected an integer >= 1, got 0"),
    ("optimizer: {confirm: 2.5}\n", r"c.yaml: optimizer.confirm: expected an integer"),
])
def test_errors_name_file_and_field(tmp_path, extra, message):
    with pytest.raises(UserError, match=message):
        load_config(cfg(tmp_path, extra))


def test_bad_budgets_and_problems(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text(BASE.replace("min: 0.1", "min: 2"))
    with pytest.raises(UserError, match=r"budgets.min: 2.0 is larger than max 0.9"):
        load_config(p)
    p.write_text(BASE.replace("fetch_box.yaml", "nope_*.yaml"))
    with pytest.raises(UserError, match=r"problems: .*nope_\*.yaml' matches no file"):
        load_config(p)
    p.write_text(BASE.replace("loss: L_q", "loss: {name: L_q, q: 1.5}"))
    with pytest.raises(UserError, match=r"loss.q"):
        load_config(p)


def test_yaml_1_2_floats_and_duplicate_keys_as_in_space_files(tmp_path):
    assert load_config(cfg(tmp_path, "segment_fraction: 5e-3\n")).segment_fraction == 0.005
    with pytest.raises(UserError, match="line 5: duplicate key 'loss'"):
        load_config(cfg(tmp_path, "loss: D_q\n"))


def test_overrides_replace_fields_and_the_config_is_frozen(tmp_path):
    c = load_config(cfg(tmp_path), overrides={"workers": 3, "engine": "python", "output": str(tmp_path / "o"),
                                              "octomap_resolution": None})
    assert (c.workers, c.engine, c.output) == (3, "python", tmp_path / "o")
    assert c.octomap_resolution == 0.02   # None: not overridden
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.workers = 1
    with pytest.raises(UserError, match="workers"):
        load_config(cfg(tmp_path), overrides={"workers": 0})


def test_run_yaml_round_trip(tmp_path):
    c = load_config(cfg(tmp_path, f"output: {tmp_path / 'run'}\nsegment_fraction: 0.01\n"))
    path = write_run_config(c)
    assert path == tmp_path / "run" / RUN_CONFIG
    back = load_run(tmp_path / "run", overrides={"workers": 5})
    assert back.fingerprint_dict()["space"] == c.fingerprint_dict()["space"]
    assert (back.segment_fraction, back.workers, back.output) == (0.01, 5, (tmp_path / "run").resolve())


def test_validate_paths_reaches_the_planning_jobs(tmp_path):
    from hyperplan.study.runner import planning_job
    c = load_config(cfg(tmp_path))
    assert c.validate_paths is None and "validate_paths" not in c.fingerprint_dict()
    job = planning_job(c, {"planner": "RRTConnect"}, 0.9, "j0")
    assert not job.validate_paths and not job.paths
    c = load_config(cfg(tmp_path, "validate_paths: true\n"))
    job = planning_job(c, {"planner": "RRTConnect"}, 0.9, "j0")
    assert job.validate_paths and job.validation_factor == 10 and not job.paths  # paths stay in the worker
    assert c.fingerprint_dict()["validate_paths"] == 10
    c = load_config(cfg(tmp_path, "validate_paths: {factor: 5}\n"))
    assert planning_job(c, {"planner": "RRTConnect"}, 0.9, "j0").validation_factor == 5


def test_confirm_reaches_every_optimizer_and_the_fingerprint(tmp_path):
    from hyperplan.study.optimize import make_optimizer
    c = load_config(cfg(tmp_path))
    assert c.confirm == 2 and c.fingerprint_dict()["optimizer"]["confirm"] == 2
    c = load_config(cfg(tmp_path, "optimizer: {confirm: 1}\n"))
    assert "confirm" not in c.fingerprint_dict()["optimizer"]     # runs made before confirmation resume
    c = load_config(cfg(tmp_path, "optimizer: {confirm: 3}\n"))
    assert c.fingerprint_dict()["optimizer"]["confirm"] == 3
    for name in ("bohb", "hyperband", "random"):
        assert make_optimizer(dataclasses.replace(c, optimizer=name, n_configs=4), c.space).confirm == 3
