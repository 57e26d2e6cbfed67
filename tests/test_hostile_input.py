"""Hostile input, through the real CLI: bounded memory and time, finite numbers, checks before writing.

Each case runs ``hyperplan`` in a subprocess as a user would, on real files,
and asserts one error line (no traceback), the exit status, and that the
output directory was not created when the input was refused. The YAML
bombs run under an address-space limit, so a regression fails the test
instead of taking the machine down.
"""

from __future__ import annotations

import json
import os
import resource
import socket
import time

import pytest

from tests.conftest import ROOT
from tests.faults import FETCH_BOX, cli, one_error_line, tiny_config

ROBOT = ROOT / "robots" / "fetch.yaml"
SCENE = ROOT / "scenes" / "box.yaml"
HOME = "[0.05, 1.32, 1.4, -0.2, 1.72, 0.0, 1.66, 0.0]"


def bomb(levels: int = 9) -> str:
    """A "billion laughs" YAML prefix: anchors a..i, ``*i`` expands to 9^9 strings."""
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for i in range(1, levels):
        prev, cur = chr(ord("a") + i - 1), chr(ord("a") + i)
        lines.append(f"{cur}: &{cur} [" + ",".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def _limited():
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


def refused(*args, timeout: float = 120) -> tuple[str, str]:
    """``hyperplan ARGS`` under a 4 GB limit: exit 2 with one error line; returns (line, stdout)."""
    proc = cli(*args, timeout=timeout, preexec_fn=_limited)
    assert proc.returncode == 2, (proc.returncode, proc.stderr[-3000:])
    return one_error_line(proc.stderr), proc.stdout


def problem(tmp_path, start: str, name: str = "p.yaml", prefix: str = "") -> str:
    path = tmp_path / name
    path.write_text(f"{prefix}robot: {ROBOT}\nscene: {SCENE}\nstart: {start}\ngoal: home\n")
    return str(path)


# -- memory and time without bound ---------------------------------------------------------
def test_an_alias_bomb_in_the_run_config_is_refused_at_load(tmp_path):
    config = tiny_config(tmp_path)
    config.write_text(bomb() + config.read_text().replace("workers: 1", "workers: *i"))
    started = time.monotonic()
    line, _ = refused("optimize", config, "--no-baseline")
    assert time.monotonic() - started < 60
    assert str(config) in line and "aliases" in line and "10,000" in line
    assert not (tmp_path / "out").exists()


def test_an_alias_bomb_as_a_problem_start_is_refused(tmp_path):
    prob = problem(tmp_path, "*i", prefix=bomb())
    line, _ = refused("plan", prob, "--time", "0.5")
    assert prob in line and "aliases" in line


def test_a_type_error_never_prints_a_huge_value_whole(tmp_path):
    # 729 strings: under the alias bound, still far too long for one line
    config = tiny_config(tmp_path)
    lol = "[&a [" + ", ".join(["lol"] * 9) + "]" + ", *a" * 8 + "]"
    value = "[&b " + lol + ", *b" * 8 + "]"
    config.write_text(config.read_text().replace("workers: 1", f"workers: {value}"))
    line, _ = refused("optimize", config, "--no-baseline")
    assert "workers: expected an integer, got [[['lol'" in line and line.endswith("...") and len(line) < 400


@pytest.mark.parametrize("budgets, field, words", [
    ("{max: 0.3, iterations: 1000}", "budgets.iterations", "below 0.001 s; at most 5"),   # was an OverflowError
    ("{max: 0.3, iterations: 25}", "budgets.iterations", "below 0.001 s"),   # was 1,903 evaluations of 3.5e-13 s
    ("{min: 0.0000001, max: 0.3}", "budgets.min", "expected a number >= 0.001"),
    ("{min: 0.1, max: 1000000}", "budgets.max", "expected a number <= 86400"),
])
def test_budgets_below_a_clock_or_beyond_a_day_are_refused(tmp_path, budgets, field, words):
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace("budgets: {min: 0.1, max: 0.3, eta: 3}", f"budgets: {budgets}"))
    line, out = refused("optimize", config, "--no-baseline")
    assert f"{config}: {field}:" in line and words in line, line
    assert "optimizing" not in out and not (tmp_path / "out").exists()


def test_a_billion_brackets_are_refused_without_building_them(tmp_path):
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace("brackets: 2", "brackets: 1000000000"))
    started = time.monotonic()
    line, _ = refused("optimize", config, "--no-baseline")
    assert time.monotonic() - started < 60
    assert f"{config}: optimizer.brackets: brackets 1000000000 plan 3,000,000,000 evaluations" in line, line
    assert not (tmp_path / "out").exists()


def test_more_workers_than_cores_are_capped_with_a_note(tmp_path):
    cores = len(os.sched_getaffinity(0))
    config = tiny_config(tmp_path, budgets=(0.05, 0.15))
    proc = cli("optimize", config, "--no-baseline", "--workers", "1000")
    assert proc.returncode == 0, proc.stderr
    assert f"note: workers 1000 > {cores} usable core(s): running {cores}" in proc.stdout
    assert f"{cores} worker(s), output" in proc.stdout
    assert f"workers: {cores}\n" in (tmp_path / "out" / "run.yaml").read_text()


# -- numbers that are not numbers ----------------------------------------------------------
@pytest.mark.parametrize("old, new, field", [
    ("min: 0.1,", "min: .nan,", "budgets.min"),
    ("max: 0.3,", "max: .nan,", "budgets.max"),
    ("max: 0.3,", "max: .inf,", "budgets.max"),
    ("workers: 1", "workers: 1\ntest_budget: .nan", "test_budget"),
    ("workers: 1", "workers: 1\nsimplify_time: .inf", "simplify_time"),
])
def test_every_number_of_a_run_config_is_finite_before_anything_is_written(tmp_path, old, new, field):
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace(old, new))
    line, out = refused("optimize", config, "--no-baseline")
    assert f"{config}: {field}: not a finite number" in line, line
    assert "optimizing" not in out and not (tmp_path / "out").exists()


def test_a_bad_bohb_setting_is_refused_before_the_store_is_written(tmp_path):
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace("name: hyperband,", "name: bohb, random_fraction: .nan,"))
    line, _ = refused("optimize", config, "--no-baseline")
    assert str(config) in line and "optimizer.random_fraction" in line
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("index, value", [(6, ".nan"), (7, ".inf"), (3, "-.inf")])   # 7 and 3: continuous
def test_a_joint_that_is_not_a_number_is_refused_by_index(tmp_path, index, value):
    values = HOME.strip("[]").split(", ")
    values[index] = value
    prob = problem(tmp_path, "[" + ", ".join(values) + "]")
    line, _ = refused("plan", prob, "--time", "0.5")
    assert line == f"hyperplan: error: {prob}: start[{index}]: not a finite number"
    config = tiny_config(tmp_path, problems=[prob])
    line, _ = refused("optimize", config, "--no-baseline")
    assert f"{prob}: start[{index}]: not a finite number" in line
    assert not (tmp_path / "out").exists()


def test_a_joint_mapping_value_that_is_not_a_number_is_refused(tmp_path):
    prob = problem(tmp_path, "home")
    text = (tmp_path / "p.yaml").read_text().replace("goal: home", "goal: {torso_lift_joint: .nan, "
                                                     "shoulder_pan_joint: 0, shoulder_lift_joint: 0, "
                                                     "upperarm_roll_joint: 0, elbow_flex_joint: 0, "
                                                     "forearm_roll_joint: 0, wrist_flex_joint: 0, "
                                                     "wrist_roll_joint: .inf}")
    (tmp_path / "p.yaml").write_text(text)
    line, _ = refused("plan", prob, "--time", "0.5")
    assert line == f"hyperplan: error: {prob}: goal: torso_lift_joint: not a finite number"


# -- check before writing --------------------------------------------------------------------
def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("address, words", [
    ("CLOSED", "Connection refused"),
    ("notaurl", "expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:99999", "Port out of range"),
    ("tcp://127.0.0.1", "no port in 1..65535"),
    ("http://127.0.0.1:8786", "expected tcp://HOST:PORT"),
])
def test_a_dask_scheduler_address_is_checked_at_once_before_writing(tmp_path, address, words):
    if address == "CLOSED":
        address = f"tcp://127.0.0.1:{_closed_port()}"
    config = tiny_config(tmp_path)
    started = time.monotonic()
    line, out = refused("optimize", config, "--no-baseline", "--dask-scheduler", address)
    assert time.monotonic() - started < 20        # was 30 s, Dask's connect timeout
    assert address in line and words in line, line
    assert "optimizing" not in out and not (tmp_path / "out").exists()


def test_a_symlink_loop_as_output_is_one_line(tmp_path):
    loop = tmp_path / "loop"
    loop.symlink_to(loop)
    config = tiny_config(tmp_path)
    line, out = refused("optimize", config, "--no-baseline", "--output", loop)
    assert str(loop) in line and "Too many levels of symbolic links" in line
    assert "optimizing" not in out


def test_the_banner_comes_after_the_checks(tmp_path):
    # found by run_optimization's own checks (a worker cannot start in 256 MB): no banner, no directory
    config = tiny_config(tmp_path)
    config.write_text(config.read_text().replace("loss: L_q", "loss: L_q\nmemory_limit_mb: 256"))
    line, out = refused("optimize", config, "--no-baseline")
    assert "memory_limit_mb" in line and "optimizing" not in out and not (tmp_path / "out").exists()


def test_plan_reports_a_goal_out_of_limits_and_plans_the_rest(tmp_path):
    prob = problem(tmp_path, "home", name="limits.yaml")
    values = HOME.strip("[]").split(", ")
    values[0] = "5.0"                                  # torso_lift_joint's limits are [0, 0.386]
    (tmp_path / "limits.yaml").write_text((tmp_path / "limits.yaml").read_text()
                                          .replace("goal: home", "goal: [" + ", ".join(values) + "]"))
    proc = cli("plan", FETCH_BOX, prob, "--once", "--time", "5", "--json")
    assert proc.returncode == 3, proc.stderr           # was exit 2 at the first, nothing planned
    assert "Traceback" not in proc.stderr
    summary = json.loads(proc.stdout)["problems"]
    assert summary["limits"]["status"] == "invalid_goal"
    assert "outside the joint limits (torso_lift_joint = 5 is outside its limits" in summary["limits"]["reason"]
    assert summary["fetch-box-nominal"]["solved"] == 1
    assert f"{prob}: goal: INVALID_GOAL:" in proc.stderr


def test_a_50_mb_problem_file_is_parsed_once_with_libyaml(tmp_path):
    import yaml

    from hyperplan.problems import problem as problem_module
    from hyperplan import yamlio
    if yaml.__with_libyaml__:
        assert issubclass(yamlio._Loader, yaml.CSafeLoader)
    prob = problem(tmp_path, "home", name="big.yaml")
    with open(prob, "a") as fh:
        fh.write("description: |\n" + ("  " + "x" * 70 + "\n") * 700_000)     # 50 MB
    parses = []
    real = yamlio.parse_yaml
    try:
        yamlio.parse_yaml = lambda text: parses.append(len(text)) or real(text)
        first = problem_module.load_problem(prob)
        second = problem_module.load_problem(prob)
    finally:
        yamlio.parse_yaml = real
    assert len([n for n in parses if n > 1e6]) == 1 and first.id == second.id == "big"
    second.start[0] = 99.0                              # each caller gets its own joint vectors
    assert problem_module.load_problem(prob).start[0] != 99.0
    started = time.monotonic()
    proc = cli("plan", prob, "--once", "--time", "0.2")
    assert proc.returncode == 0, proc.stderr
    assert time.monotonic() - started < 40              # was 85 s (pure-Python PyYAML, three parses)


def test_benchmark_checks_its_dask_address_before_making_its_folder(tmp_path):
    address = f"tcp://127.0.0.1:{_closed_port()}"
    line, out = refused("benchmark", FETCH_BOX, "--planner", "RRTConnect", "--time", "0.2",
                        "--output", tmp_path / "bench", "--dask-scheduler", address)
    assert address in line and "Connection refused" in line and not (tmp_path / "bench").exists()
    assert "benchmarking" not in out     # the banner comes after the checks
    line, _ = refused("benchmark", FETCH_BOX, "--planner", "RRTConnect", "--time", "0.2",
                      "--output", tmp_path / "bench", "--dask-scheduler", "tcp://h:99999")
    assert "Port out of range" in line and not (tmp_path / "bench").exists()


def test_benchmark_caps_its_workers_with_a_note(tmp_path):
    cores = len(os.sched_getaffinity(0))
    proc = cli("benchmark", FETCH_BOX, "--planner", "RRTConnect", "--time", "0.2", "--output", tmp_path / "b",
               "--workers", "1000", "--engine", "python")
    assert proc.returncode == 0, proc.stderr
    assert f"note: 1000 workers > {cores} usable core(s): running {cores}" in proc.stderr
