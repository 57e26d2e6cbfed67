"""``hyperplan export moveit``: checked against the schema MoveIt's OMPL plugin reads."""

import re

import pytest
import yaml

from hyperplan.cli import main
from hyperplan.engines.describe import engine_registry
from hyperplan.exports.moveit import MOVEIT_PLANNERS, PROJECTION_PATTERN
from hyperplan.robot.description import load_robot
from tests.conftest import ROOT

FETCH = ROOT / "robots" / "fetch.yaml"
#: Keys MoveIt's planning context consumes itself before passing the rest to OMPL's setParams.
MOVEIT_KEYS = {"type", "projection_evaluator", "longest_valid_segment_fraction", "optimization_objective",
               "multi_query_planning_enabled"}


def check_moveit_schema(doc: dict, robot_yaml) -> None:
    """ompl_planning.yaml as moveit_planners_ompl reads it: planner_configs + groups listing them."""
    assert set(doc) >= {"planner_configs"}
    configs = doc["planner_configs"]
    assert isinstance(configs, dict) and configs
    registry = engine_registry("auto")
    desc = load_robot(robot_yaml)
    links = {link.name for link in desc.urdf.robot.links}
    ompl_name = {"KPIECE": "KPIECE1", "BKPIECE": "BKPIECE1", "LBKPIECE": "LBKPIECE1"}
    for name, entry in configs.items():
        assert re.fullmatch(r"[A-Za-z0-9_]+", name)
        m = re.fullmatch(r"geometric::(\w+)", entry["type"])
        assert m, entry["type"]
        planner = ompl_name.get(m.group(1), m.group(1))
        assert planner in MOVEIT_PLANNERS
        spec = registry.get(planner)
        for key, value in entry.items():
            assert isinstance(value, (str, int, float)) and not isinstance(value, bool), (key, value)
            if key not in MOVEIT_KEYS:
                assert key in spec.params and key != "projection", key   # an OMPL ParamSet name
        if "projection_evaluator" in entry:
            pe = entry["projection_evaluator"]
            assert PROJECTION_PATTERN.match(pe)
            inner = pe[pe.index("(") + 1:-1].split(",")
            if pe.startswith("link("):
                assert inner[0] in links
            else:
                assert all(j in desc.joints for j in inner)
    groups = {k: v for k, v in doc.items() if k != "planner_configs"}
    assert groups
    for value in groups.values():
        assert isinstance(value["planner_configs"], list)
        assert all(n in configs for n in value["planner_configs"])
        if "default_planner_config" in value:
            assert value["default_planner_config"] in configs


def test_quickstart_configuration(tmp_path, capsys):
    best = tmp_path / "best.yaml"
    best.write_text("planner: BKPIECE1\nparams: {range: 1.29, border_fraction: 0.9, projection: end_effector}\n")
    assert main(["export", "moveit", str(best), "--robot", str(FETCH)]) == 0
    out = capsys.readouterr().out
    assert "config/ompl_planning.yaml" in out and "planner_id HyperPlanBKPIECE1" in out
    doc = yaml.safe_load((tmp_path / "ompl_planning.yaml").read_text())
    check_moveit_schema(doc, FETCH)
    assert doc["planner_configs"]["HyperPlanBKPIECE1"] == {
        "type": "geometric::BKPIECE", "range": 1.29, "border_fraction": 0.9,
        "projection_evaluator": "link(gripper_link)"}
    assert doc["arm_with_torso"]["planner_configs"] == ["HyperPlanBKPIECE1"]


def test_group_name_and_joint_projection(tmp_path, capsys):
    best = tmp_path / "best.yaml"
    best.write_text("planner: KPIECE1\nparams: {range: 2.0, projection: shoulder}\n")
    assert main(["export", "moveit", str(best), "--robot", str(FETCH), "--group", "arm", "--name", "Tuned",
                 "--output", "-"]) == 0
    doc = yaml.safe_load(capsys.readouterr().out)
    check_moveit_schema(doc, FETCH)
    assert doc["planner_configs"]["Tuned"]["projection_evaluator"] == "joints(shoulder_pan_joint,shoulder_lift_joint)"
    assert doc["planner_configs"]["Tuned"]["type"] == "geometric::KPIECE"
    assert doc["arm"]["planner_configs"] == ["Tuned"]


def test_best_of_a_real_run(tiny_run, capsys):
    # robot found through the run that wrote best.yaml; booleans as 1/0
    assert main(["export", "moveit", str(tiny_run / "best.yaml")]) == 0
    doc = yaml.safe_load((tiny_run / "ompl_planning.yaml").read_text())
    check_moveit_schema(doc, FETCH)
    group = doc["arm_with_torso"]
    assert group["longest_valid_segment_fraction"] == pytest.approx(0.005)


def test_bad_input(tmp_path, capsys):
    best = tmp_path / "best.yaml"
    best.write_text("params: {range: 1}\n")
    assert main(["export", "moveit", str(best), "--robot", str(FETCH)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"hyperplan: error: {best}: planner: missing (required)"]
    best.write_text("planner: RRTConnect\n")
    assert main(["export", "moveit", str(best)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "source" in err[0] and "--robot" in err[0]
    assert main(["export", "moveit", str(best), "--robot", str(FETCH), "--name", "has space"]) == 2
    assert "--name" in capsys.readouterr().err
    best.write_text("planner: RRTConnect\nparams: {rnage: 1.0}\n")
    assert main(["export", "moveit", str(best), "--robot", str(FETCH)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"hyperplan: error: {best}: params: planner RRTConnect has no "
                                               "parameter 'rnage'; valid: ")
