"""Start and goal checked before any planning: optimize refuses, plan reports each bad problem and plans the rest."""

import json

import pytest

from tests.conftest import ROOT
from tests.faults import FETCH_BOX, cli, one_error_line, tiny_config

SCENES = {
    # a slab through the torso: every state collides, the start is reported
    "start": "objects:\n  - {name: slab, box: [0.25, 0.5, 0.15], position: [0.15, 0, 0.75]}\n",
    # a block where the box problem's gripper goes
    "goal": "objects:\n  - {name: block, box: [0.3, 0.3, 0.3], position: [0.8, 0, 0.8]}\n",
}


@pytest.fixture
def bad_problems(tmp_path):
    """Copies of the Fetch box problem whose start / goal is in collision."""
    out = {}
    for which, scene in SCENES.items():
        (tmp_path / f"scene_{which}.yaml").write_text(f"name: blocked_{which}\n" + scene)
        text = FETCH_BOX.read_text().replace("../../robots/fetch.yaml", str(ROOT / "robots" / "fetch.yaml"))
        text = text.replace("../box.yaml", f"scene_{which}.yaml").replace("fetch-box-nominal", f"bad-{which}")
        path = tmp_path / f"bad_{which}.yaml"
        path.write_text(text)
        out[which] = path
    return out


def test_optimize_refuses_an_unplannable_problem_before_writing_anything(tmp_path, bad_problems):
    config = tiny_config(tmp_path, problems=[FETCH_BOX, bad_problems["goal"]])
    proc = cli("optimize", config, "--no-baseline")
    assert proc.returncode == 2, proc.stderr
    line = one_error_line(proc.stderr)
    assert f"{bad_problems['goal']}: goal: the goal state is in collision (" in line
    assert not (tmp_path / "out").exists()   # nothing written


def test_plan_reports_each_invalid_problem_and_plans_the_others(bad_problems):
    proc = cli("plan", FETCH_BOX, bad_problems["start"], bad_problems["goal"], "--once", "--time", "5", "--json")
    assert proc.returncode == 3, proc.stderr
    summary = json.loads(proc.stdout)
    problems = summary["problems"]
    assert problems["bad-start"]["status"] == "invalid_start"
    assert "start state is in collision" in problems["bad-start"]["reason"]
    assert problems["bad-goal"]["status"] == "invalid_goal"
    assert "goal state is in collision" in problems["bad-goal"]["reason"]
    assert problems["fetch-box-nominal"]["solved"] == 1 and summary["status"] == "SUCCESS"
    for which in ("start", "goal"):
        assert f"{bad_problems[which]}: {which}: INVALID_{which.upper()}:" in proc.stderr
    # plan output names the engine and the OMPL version it planned with
    assert summary["engine"] in ("native", "python") and summary["ompl_version"] in ("1.5.2", "2.0.1")
