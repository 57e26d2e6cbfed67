"""plan takes the run-config settings that change a plan, and reproduce writes the command that uses them."""

import json
import shlex

from hyperplan.cli import main
from hyperplan.study.config import load_config
from hyperplan.study.reproduce import plan_arguments, plan_command
from tests.robot.small_arm import write_small_arm


def problem(tmp_path):
    robot = write_small_arm(tmp_path, disabled=True)
    (tmp_path / "scene.yaml").write_text(
        "objects:\n  - {name: post, box: {size: [0.08, 0.08, 0.5]}, position: [0.35, 0.0, 0.25]}\n")
    path = tmp_path / "reach.yaml"
    path.write_text(f"id: reach\nrobot: {robot.name}\nscene: scene.yaml\nstart: home\n"
                    "goal: [3.0, 0.8, 0.6, 0.0]\n")
    return path


def plan_json(capsys, *argv):
    assert main(["plan", *argv, "--json", "--records"]) == 0
    return json.loads(capsys.readouterr().out)


def test_segment_fraction_and_job_id_change_the_plan(tmp_path, capsys):
    path = problem(tmp_path)
    base = [str(path), "--once", "--engine", "python", "--time", "5"]
    coarse = plan_json(capsys, *base, "--segment-fraction", "0.05")
    fine = plan_json(capsys, *base, "--segment-fraction", "0.0005")
    assert coarse["segment_fraction"] == 0.05 and fine["segment_fraction"] == 0.0005
    c, f = (s["problems"]["reach"]["records"][0] for s in (coarse, fine))
    assert c["status"] == f["status"] == "exact"
    assert f["checks"] > 5 * c["checks"]        # a finer resolution checks more states per motion
    a = plan_json(capsys, *base, "--job-id", "it0-b0-c3")
    b = plan_json(capsys, *base, "--job-id", "it0-b0-c3")
    other = plan_json(capsys, *base, "--job-id", "it0-b0-c4")
    rec = [s["problems"]["reach"]["records"][0] for s in (a, b, other)]
    assert rec[0]["length"] == rec[1]["length"] and rec[0]["checks"] == rec[1]["checks"]   # same seeds
    assert rec[0]["checks"] != rec[2]["checks"]


def test_max_runs_bounds_replanning(tmp_path, capsys):
    out = plan_json(capsys, str(problem(tmp_path)), "--engine", "python", "--time", "5", "--max-runs", "3")
    assert out["problems"]["reach"]["runs"] == 3 and out["max_runs"] == 3


def test_bad_values_are_one_line_errors(tmp_path, capsys):
    assert main(["plan", str(problem(tmp_path)), "--segment-fraction", "0"]) == 2
    assert "--segment-fraction: expected a positive number, got 0" in capsys.readouterr().err


def test_the_run_command_carries_the_run_settings(tmp_path, capsys):
    problem(tmp_path)
    cfg_file = tmp_path / "run.yaml"
    cfg_file.write_text("problems: [reach.yaml]\nloss: D_q\nbudgets: {min: 0.5, max: 2}\nengine: python\n"
                        "segment_fraction: 0.002\nmax_runs: 4\nsimplify_time: 0.3\nvalidate_paths: {factor: 5}\n"
                        "optimizer: {seed: 7}\noutput: out\n")
    cfg = load_config(cfg_file)
    args = plan_arguments(cfg, 2.0, job_id="it1-b0-c2")
    assert args == ["--time", "2", "--simplify", "--segment-fraction", "0.002", "--max-runs", "4",
                    "--simplify-time", "0.3", "--engine", "python", "--seed", "7", "--validate",
                    "--validation-factor", "5", "--job-id", "it1-b0-c2"]
    best = tmp_path / "best.yaml"
    best.write_text("planner: RRTConnect\nparams: {range: 1.5}\n")
    words = shlex.split(plan_command(cfg, best, 2.0))
    assert words[:2] == ["hyperplan", "plan"]
    assert main(words[1:] + ["--json"]) == 0             # the command runs as printed
    out = json.loads(capsys.readouterr().out)
    assert out["segment_fraction"] == 0.002 and out["max_runs"] == 4 and out["seed"] == 7
    assert out["problems"]["reach"]["runs"] <= 4
