"""Generation: deterministic for a seed, goals on the grasp target, MoveIt export, bounded failure."""

import filecmp

import numpy as np
import pytest

pytest.importorskip("ompl")

from hyperplan.cli import main  # noqa: E402
from hyperplan.errors import UserError  # noqa: E402
from hyperplan.problems.ik import pose_error  # noqa: E402
from hyperplan.problems.problem import load_problem  # noqa: E402
from hyperplan.problems.classes import grasp_target, load_class  # noqa: E402
from hyperplan.problems.generate import Settings, generate  # noqa: E402
from hyperplan.robot.model import RobotModel  # noqa: E402
from hyperplan.yamlio import load_yaml  # noqa: E402

# Generation runs in this process here, and the solvability check loads the ompl wheel in it: so no
# test here asks for the other collision models (--valid-in), whose check loads the native engine;
# tests/problems/test_generate_models.py tests those in child processes.
MESHES_ONLY = ()


def _generate(easy_class, out, **kw):
    kw.setdefault("valid_in", MESHES_ONLY)
    s = Settings(robot="fetch", class_name=str(easy_class), count=2, seed=7, out=out,
                 ik_restarts=20, **kw)
    return generate(s, log=lambda msg: None)


def test_same_seed_same_files(easy_class, tmp_path):
    a, b = tmp_path / "one" / "set", tmp_path / "two" / "set"
    _generate(easy_class, a)
    _generate(easy_class, b)
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    assert {"problem0001.yaml", "problem0002.yaml", "scene0001.yaml", "scene0002.yaml",
            "manifest.yaml", "README.md"} <= set(names)
    match, mismatch, errors = filecmp.cmpfiles(a, b, names, shallow=False)
    assert not mismatch and not errors
    # another seed gives other scenes
    c = tmp_path / "three" / "set"
    s = Settings(robot="fetch", class_name=str(easy_class), count=1, seed=8, out=c,
                 ik_restarts=20, valid_in=MESHES_ONLY)
    generate(s, log=lambda msg: None)
    assert (c / "scene0001.yaml").read_text() != (a / "scene0001.yaml").read_text()


def test_goal_reaches_the_grasp_target_and_moveit_export_matches(easy_class, tmp_path):
    out = tmp_path / "set"
    m = _generate(easy_class, out, moveit=True)
    cls = load_class(easy_class)
    placement = cls.placement("fetch")
    for inst in m["instances"]:
        prob = load_problem(out / inst["problem"])
        model = RobotModel(prob.robot)
        checker = model.checker(prob.scene.obstacles)
        assert checker.is_valid(prob.start) and checker.is_valid(prob.goal)
        obj = next(o for o in prob.scene.obstacles if o.name == inst["target"])
        target = grasp_target(obj.pose, cls.grasp_offset, placement.ee_offset)
        dp, dr = pose_error(model.end_effector_pose(prob.goal)[0], target)
        assert dp <= cls.position_tolerance and dr <= cls.orientation_tolerance
        # the same problem through MoveIt's files
        mv = out / "moveit" / "problem.yaml"
        mv.write_text(f"robot: {prob.robot.file}\nscene: {inst['moveit'][0].split('/')[-1]}\n"
                      f"request: {inst['moveit'][1].split('/')[-1]}\n")
        other = load_problem(mv)
        assert np.allclose(other.start, prob.start) and np.allclose(other.goal, prob.goal)
        assert [o.name for o in other.scene.obstacles] == [o.name for o in prob.scene.obstacles]
        for o1, o2 in zip(other.scene.obstacles, prob.scene.obstacles):
            assert np.allclose(o1.pose, o2.pose, atol=1e-5) and o1.shape.kind == o2.shape.kind
            assert np.allclose(o1.shape.size, o2.shape.size)
        mv.unlink()


def test_no_planner_decides_by_default_and_the_check_never_uses_the_baseline(easy_class, tmp_path):
    m = _generate(easy_class, tmp_path / "plain")
    assert m["solvability_check"] == "none"
    assert "not_solvable" in m["rejected"] and m["rejected"]["not_solvable"] == 0
    assert "--check-solvable" not in m["command"] and "no planner decided" in (tmp_path / "plain" / "README.md").read_text()
    with pytest.raises(UserError, match="RRTConnect is the baseline planner"):
        Settings(robot="fetch", class_name=str(easy_class), count=1, seed=7, out=tmp_path / "x",
                 check_planners=("PRM", "RRTConnect"))
    with pytest.raises(UserError, match="has no planner 'Nope'"):
        _generate(easy_class, tmp_path / "bad", check_planners=("Nope",))


def test_the_optional_check_keeps_what_another_planner_solves(easy_class, tmp_path):
    plain = _generate(easy_class, tmp_path / "plain")
    checked = _generate(easy_class, tmp_path / "checked", check_planners=("BKPIECE1", "PRM"), check_time=5.0)
    assert checked["solvability_check"] == {"planners": ["BKPIECE1", "PRM"], "time": 5.0}
    assert "--check-solvable BKPIECE1,PRM --check-time 5" in checked["command"]
    # the easy class is solvable: the same attempts are kept, each names its solver
    assert [e["attempt"] for e in checked["instances"]] == [e["attempt"] for e in plain["instances"]]
    assert all(e["solved_by"].split()[0] in ("BKPIECE1", "PRM") for e in checked["instances"])


def test_unreachable_target_ends_with_a_clear_error(easy_class, tmp_path):
    far = tmp_path / "far.yaml"
    far.write_text(easy_class.read_text().replace("[0.8, 0, 0.68]", "[4.0, 0, 0.68]"))
    with pytest.raises(UserError, match=r"only 0 of 1 instances after 2 attempts \(rejected: 2 no ik\)"):
        generate(Settings(robot="fetch", class_name=str(far), count=1, seed=0, out=tmp_path / "o",
                          max_attempts=2, ik_restarts=2, valid_in=MESHES_ONLY), log=lambda msg: None)
    m = load_yaml(tmp_path / "o" / "manifest.yaml")
    assert m["rejected"]["no_ik"] == 2
    assert [(r["attempt"], r["reason"]) for r in m["rejections"]] == [(0, "no_ik"), (1, "no_ik")]
    assert all(r["detail"].startswith("Can1: ") for r in m["rejections"])


def test_cli_errors_are_user_errors(tmp_path, capsys):
    assert main(["problems", "generate", "--robot", "fetch", "--class", "kitchen", "--output", str(tmp_path / "x")]) == 2
    assert "unknown class 'kitchen'" in capsys.readouterr().err
    assert main(["problems", "generate", "--robot", "panda", "--class", "box", "--output", str(tmp_path / "x")]) == 2
    assert "no placement for robot 'panda'" in capsys.readouterr().err
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("mine")
    assert main(["problems", "generate", "--robot", "fetch", "--class", "box", "--output", str(tmp_path / "busy")]) == 2
    assert "not a generated set" in capsys.readouterr().err


def test_instances_colliding_in_the_octomap_are_rejected(easy_class, tmp_path):
    """At a coarse resolution the octomap's cells swell the can and the table past the grasp pose: every
    attempt that passes on meshes is rejected there, counted in the manifest, and the error says why."""
    out = tmp_path / "coarse"
    with pytest.raises(UserError, match="octomap collision"):
        _generate(easy_class, out, octomap_resolution=0.25, max_attempts=4)
    m = load_yaml(out / "manifest.yaml")
    assert m["octomap_check"] == 0.25 and m["rejected"]["octomap_collision"] > 0
    assert all(r["detail"].startswith(("start at 0.25 m", "goal at 0.25 m"))
               for r in m["rejections"] if r["reason"] == "octomap_collision")
    # the default (0.02 m) keeps instances, and says in the manifest that it checked
    fine = _generate(easy_class, tmp_path / "fine")
    assert fine["octomap_check"] == 0.02 and len(fine["instances"]) == 2
    assert "--octomap-resolution" not in fine["command"]
