"""collision: vamp in the native engine: VAMP's robots and checks, OMPL's planners on them, refusals.

Engine checks run in a child process (``vamp_probe.py``) or through the CLI,
so the native extension never loads next to the ``ompl`` wheel of other tests.
Agreement with the meshes (VAMP's false frees) is measured in
``benchmarks/vamp_trust.py``, not asserted here: VAMP's spheres are not
conservative, which is why its solutions are re-validated on the meshes.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from tests.conftest import vamp_available

ROOT = Path(__file__).resolve().parents[2]
PROBE = Path(__file__).with_name("vamp_probe.py")
FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def probe(command: str, args: dict, timeout: float = 600) -> dict:
    proc = subprocess.run([sys.executable, str(PROBE), command, json.dumps(args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f"probe {command} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def cli(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperplan.cli", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


pytestmark = pytest.mark.skipif(not vamp_available(), reason="native engine without collision: vamp, or no AVX2")


STICK_URDF = """<?xml version="1.0"?>
<robot name="stick">
  <link name="base"><collision><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.04" length="0.4"/></geometry>
  </collision></link>
  <link name="tip"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="tip"/><origin xyz="0 0 0.4"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
</robot>
"""
STICK = """name: stick
urdf: stick.urdf
joints: [j1, j2]
end_effector: tip
home: [0.0, 0.0]
allowed_collisions: [[base, upper], [upper, tip]]
"""


def speed_planners() -> list[str]:
    space = yaml.safe_load((ROOT / "configs" / "spaces" / "speed.yaml").read_text())
    return list(space["parameters"]["planner"]["choices"])


def write_problem(tmp_path: Path, objects: list[dict], base_offset: dict | None = None, robot: str | None = None,
                  start="home", goal="home", name: str = "p") -> Path:
    scene = {"name": f"{name}-scene", "objects": objects}
    if base_offset:
        scene["base_offset"] = base_offset
    (tmp_path / f"{name}-scene.yaml").write_text(yaml.safe_dump(scene))
    problem = {"id": name, "robot": robot or str(ROOT / "robots" / "fetch.yaml"), "scene": f"{name}-scene.yaml",
               "start": start, "goal": goal}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(problem))
    return path


def test_engine_names_vamps_robots_by_their_joints():
    info = probe("info", {})
    assert info["built"] and info["cpu"]
    robots = {r["name"]: r for r in info["robots"]}
    assert set(robots) == {"fetch", "baxter", "panda", "ur5"}
    fetch = yaml.safe_load((ROOT / "robots" / "fetch.yaml").read_text())
    assert robots["fetch"]["joints"] == fetch["joints"]
    assert len(robots["baxter"]["joints"]) == 14


@pytest.mark.slow
def test_each_planner_of_the_speed_space_solves_a_fetch_problem():
    planners = speed_planners()
    # (a generous budget: a run ends at its first solution; LazyPRM needs about 5 s of CPU here, on meshes
    # it finds none in 20 s)
    out = probe("plan", {"problem": FETCH_BOX, "planners": planners, "budget": 60.0})
    for name in planners:
        assert out[name]["status"] == "exact", (name, out[name])
        # the path's every edge passes VAMP's own motion check (what the planner was told)
        assert out[name]["edges_valid"], (name, out[name])
        assert out[name]["checks"] > 0


@pytest.mark.parametrize("robot,link", [("robots/fetch.yaml", "wrist_flex_link"),
                                        ("robots/baxter_left.yaml", "left_lower_forearm"),
                                        ("robots/panda.yaml", "panda_link5"), ("robots/ur5.yaml", "wrist_2_link")])
def test_vamps_robot_stands_where_ours_does(robot, link):
    # VAMP's frames are its URDF's root, as ours: a sphere at our forward kinematics' link origin touches it
    if not (ROOT / robot).exists():
        pytest.skip(f"no {robot}")
    r = probe("frames", {"robot": robot, "link": link, "n": 50})
    assert r["hit"] == r["n"] == 50, r


def test_last_valid_is_the_last_free_state_before_the_first_collision():
    r = probe("last_valid", {"problem": FETCH_BOX, "n": 60})
    assert r["colliding_edges"] >= 60 and r["free_edges"] >= 20
    assert r["rake_disagrees"] == 0, r       # both overloads check the same states
    assert r["free_t_not_1"] == 0, r
    assert r["last_not_free"] == 0, r
    assert r["earlier_collision"] == 0, r
    assert r["next_not_colliding"] == 0, r
    assert 0 <= r["t_range"][0] < r["t_range"][1] < 1, r


@pytest.mark.parametrize("shape", [{"box": {"size": [0.3, 0.3, 0.3]}}, {"cylinder": {"radius": 0.15, "length": 0.3}},
                                   {"sphere": {"radius": 0.15}}])
def test_an_obstacle_on_the_robot_collides_one_away_does_not(tmp_path, shape):
    # the scene frame is 2 m along y and turned 90 degrees about z from the robot's base:
    # scene (-2, 0, 0.3) is base (0, 0, 0.3), inside Fetch's base; scene (0, 0, 0.3) is base (0, 2, 0.3)
    offset = {"position": [0, 2, 0], "orientation": [0, 0, 0.7071068, 0.7071068]}
    on = write_problem(tmp_path, [{"name": "on", **shape, "position": [-2, 0, 0.3]}], offset, name="on")
    away = write_problem(tmp_path, [{"name": "away", **shape, "position": [0, 0, 0.3]}], offset, name="away")
    assert probe("states", {"problem": str(on)}) == {"vamp": [False], "mesh": [False]}
    assert probe("states", {"problem": str(away)}) == {"vamp": [True], "mesh": [True]}


@pytest.mark.slow
def test_octomap_cells_are_vamps_point_cloud(tmp_path):
    box = {"box": {"size": [0.3, 0.3, 0.3]}}
    on = write_problem(tmp_path, [{"name": "on", **box, "position": [0, 0, 0.3]}], name="on")
    away = write_problem(tmp_path, [{"name": "away", **box, "position": [0, 2, 0.3]}], name="away")
    assert probe("states", {"problem": str(on), "representation": "octomap"}) == {"vamp": [False], "mesh": [False]}
    assert probe("states", {"problem": str(away), "representation": "octomap"}) == {"vamp": [True], "mesh": [True]}
    r = cli("plan", str(away), "--collision", "vamp", "--representation", "octomap", "--once", "--time", "1", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["problems"]["away"]["statuses"] == {"exact": 1}


def test_scene_meshes_are_refused_in_one_line(tmp_path):
    mesh = next((Path.home() / ".cache").glob("hyperplan/models/*/fetch/meshes/*.STL"), None)
    if mesh is None:
        pytest.skip("no cached mesh")
    path = write_problem(tmp_path, [{"name": "blob", "mesh": {"file": str(mesh)}, "position": [0, 2, 0]}])
    r = cli("plan", str(path), "--collision", "vamp", "--once")
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "mesh" in lines[0] and "representation: octomap" in lines[0], r.stderr


def test_refusals_name_the_engine_or_robot_and_write_nothing(tmp_path):
    r = cli("plan", FETCH_BOX, "--collision", "vamp", "--engine", "python", "--once")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "python engine" in r.stderr and "native" in r.stderr
    # a robot none of VAMP's: joints j1, j2
    (tmp_path / "stick.urdf").write_text(STICK_URDF)
    (tmp_path / "stick.yaml").write_text(STICK)
    problem = write_problem(tmp_path, [], robot=str(tmp_path / "stick.yaml"), name="p_stick")
    r = cli("plan", str(problem), "--collision", "vamp", "--once")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "robot stick" in r.stderr and "fetch, baxter, panda, ur5" in r.stderr
    # optimize refuses before its output folder exists
    out = tmp_path / "run"
    cfg = {"problems": [FETCH_BOX], "loss": "L_q", "budgets": {"max": 0.5}, "engine": "python",
           "collision": "vamp", "output": str(out)}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = cli("optimize", str(tmp_path / "c.yaml"), "--no-baseline")
    assert r.returncode == 2 and "python engine" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_plan_json_names_the_model_and_counts_rejected_paths():
    r = cli("plan", FETCH_BOX, "--collision", "vamp", "--once", "--time", "5", "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["collision"] == "vamp" and s["engine"] == "native"
    p = s["problems"]["fetch-box-nominal"]
    # re-validated on the meshes by default: the count is there whatever it is
    assert "invalid_paths" in p and p["solved"] + p["invalid_paths"] == 1
    r = cli("plan", FETCH_BOX, "--collision", "vamp", "--once", "--time", "5", "--json", "--no-validate")
    assert "invalid_paths" not in json.loads(r.stdout)["problems"]["fetch-box-nominal"]


def test_a_fetch_file_that_holds_the_torso_is_vamps_fetch(tmp_path):
    robot = yaml.safe_load((ROOT / "robots" / "fetch.yaml").read_text())
    robot.update(name="fetch_arm", joints=robot["joints"][1:], home=robot["home"][1:],
                 projection_joints=robot["projection_joints"], continuous=robot["continuous"])
    (tmp_path / "arm.yaml").write_text(yaml.safe_dump(robot))
    problem = write_problem(tmp_path, [], robot=str(tmp_path / "arm.yaml"), name="p_arm")
    r = cli("plan", str(problem), "--collision", "vamp", "--once")
    # the torso is VAMP's joint too: neither planned nor held, so refused in one line
    assert r.returncode == 2 and "torso_lift_joint" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    robot["other_joints"] = {"torso_lift_joint": 0.1}
    (tmp_path / "arm.yaml").write_text(yaml.safe_dump(robot))
    held = [1.32, 1.4, -0.2, 1.72, 0.0, 1.66, 0.0]
    states = probe("states", {"problem": str(problem), "states": [held]})
    assert states == {"vamp": [True], "mesh": [True]}


# slow tier: on a fresh model cache the default self check fits Baxter's, Panda's and UR5's sphere
# models first (about a minute each on 2 cores), which alone took the default tier past 5 minutes
@pytest.mark.slow
def test_a_one_arm_baxter_file_holds_the_other_arm():
    r = cli("plan", str(ROOT / "scenes" / "problems" / "baxter_table.yaml"), "--collision", "vamp", "--once",
            "--time", "5", "--json", "--no-validate")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["problems"]["baxter_table"]["solved"] == 1


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["panda", "ur5"])
def test_panda_and_ur5_by_joint_names(tmp_path, robot):
    models = Path.home() / ".cache" / "hyperplan" / "models" / "vamp-planner-0.6.4"
    spec = {"panda": ([f"panda_joint{i}" for i in range(1, 8)], "panda_hand",
                      [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], [2.35, 1.0, 0.0, -0.8, 0.0, 2.5, 0.785]),
            "ur5": (["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
                     "wrist_3_joint"], "ee_link", [0.0, -1.57, 1.2, -1.2, -1.57, 0.0],
                    [1.5, -1.2, 1.0, -1.4, -1.57, 0.5])}
    joints, ee, start, goal = spec[robot]
    desc = {"name": f"my_{robot}", "urdf": f"{{models}}/{robot}/{robot}.urdf",
            "srdf": f"{{models}}/{robot}/{robot}.srdf", "joints": joints, "end_effector": ee, "home": start,
            "allowed_collisions": "srdf", "projection_joints": joints[:2]}
    if not (models / robot / f"{robot}.urdf").exists():
        pytest.skip(f"no cached {robot} model")
    (tmp_path / "robot.yaml").write_text(yaml.safe_dump(desc))
    problem = write_problem(tmp_path, [{"name": "ball", "sphere": {"radius": 0.1}, "position": [2.0, 2.0, 2.0]}],
                            robot=str(tmp_path / "robot.yaml"), start=dict(zip(joints, start)),
                            goal=dict(zip(joints, goal)), name=robot)
    r = cli("plan", str(problem), "--collision", "vamp", "--once", "--time", "5", "--json", "--no-validate")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["problems"][robot]["solved"] == 1


def test_optimize_under_vamp_records_the_model_and_counts_rejected_paths(tmp_path):
    cfg = {"problems": [FETCH_BOX], "loss": "L_q", "budgets": {"max": 0.2}, "collision": "vamp", "workers": 1,
           "optimizer": {"name": "random", "n_configs": 2, "seed": 0}, "space": str(ROOT / "configs" / "spaces" /
                                                                                    "speed.yaml"),
           "output": str(tmp_path / "run")}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = cli("optimize", str(tmp_path / "c.yaml"), "--no-baseline")
    assert r.returncode == 0, r.stderr
    assert "re-validation (1x finer, on the meshes)" in r.stdout, r.stdout
    run = yaml.safe_load((tmp_path / "run" / "run.yaml").read_text())
    assert run["collision"] == "vamp" and run["validate_paths"] == {"factor": 1.0}


# A Fetch state (fetch_mbm.yaml) whose head and upper arm overlap on the meshes by a few
# millimetres that VAMP's spheres miss (found by benchmarks/vamp_trust.py's uniform states).
HEAD_ON_UPPERARM = [0.3392860275793114, -1.4063692948310333, -1.1704290407039137, -1.4356118468025516,
                    -0.7697762475882992, -1.456432693011078, -1.3441032848342715, -1.3755476425167574]
HOME = [0.1, 1.32, 1.4, -0.2, 1.72, 0.0, 1.66, 0.0]


def _empty_mbm_problem(tmp_path: Path) -> Path:
    return write_problem(tmp_path, [], robot=str(ROOT / "robots" / "fetch_mbm.yaml"), name="empty")


def test_a_head_on_upperarm_state_vamp_alone_frees_is_refused_by_default(tmp_path):
    problem = _empty_mbm_problem(tmp_path)
    r = probe("options", {"problem": str(problem), "states": [HEAD_ON_UPPERARM, HOME],
                          "sides": {"vamp_alone": [0.0, False], "default": [0.005, True]}})
    assert r["mesh"] == [False, True] and r["mesh_contact"][0] == "head_pan_link touches upperarm_roll_link"
    assert r["vamp_alone"] == [True, True]       # VAMP's own spheres: free
    assert r["default"] == [False, True], r      # the self check on our spheres, confirmed on the meshes
    assert r["default_contact"][0] == "head_pan_link touches upperarm_roll_link"


def test_an_edge_through_a_self_collision_is_refused_by_both_overloads(tmp_path):
    problem = _empty_mbm_problem(tmp_path)
    # into the colliding state from a free one 0.3 rad away (the edge's end state is checked)
    q = np.asarray(HEAD_ON_UPPERARM)
    a = q.copy()
    a[1] -= 0.3
    edges = [[list(a), list(q)], [HOME, HOME]]
    r = probe("options", {"problem": str(problem), "states": [list(a)], "edges": edges,
                          "sides": {"vamp_alone": [0.0, False], "default": [0.005, True]}})
    assert r["mesh"] == [True], r                # the edge starts free on the meshes
    assert r["vamp_alone_edges"] == [True, True] and r["vamp_alone_edges_last_valid"] == [True, True], r
    assert r["default_edges"] == [False, True] and r["default_edges_last_valid"] == [False, True], r


def test_padding_refuses_states_grazing_an_obstacle_and_frees_none():
    r = probe("scene_false_frees", {"problem": FETCH_BOX, "padding": 0.01, "n": 600})
    assert r["scene_false_free"] >= 10, r        # near the box, VAMP alone frees states the meshes do not
    assert r["refused_padded"] >= 0.8 * r["scene_false_free"], r
    assert r["padding_frees"] == 0, r            # a grown obstacle only ever adds collisions


@pytest.mark.slow
def test_vamp_options_in_run_config_and_plan_are_checked(tmp_path):
    base = {"problems": [FETCH_BOX], "loss": "L_q", "budgets": {"max": 0.5}, "output": str(tmp_path / "run")}
    for extra, word in [({"collision": "vamp", "vamp": {"padding": -0.01}}, "padding"),
                        ({"collision": "vamp", "vamp": {"pad": 0.01}}, "pad"),
                        ({"collision": "mesh", "vamp": {"padding": 0.01}}, "collision: vamp")]:
        (tmp_path / "c.yaml").write_text(yaml.safe_dump({**base, **extra}))
        r = cli("optimize", str(tmp_path / "c.yaml"), "--no-baseline")
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and word in r.stderr, r.stderr
        assert not (tmp_path / "run").exists()
    r = cli("plan", FETCH_BOX, "--vamp-padding", "0.02", "--once")
    assert r.returncode == 2 and "only with --collision vamp" in r.stderr
    r = cli("plan", FETCH_BOX, "--collision", "vamp", "--vamp-padding", "0.02", "--no-vamp-self-check", "--once",
            "--time", "5", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["vamp"] == {"padding": 0.02, "self_check": False, "lazy": False}
    r = cli("plan", FETCH_BOX, "--collision", "vamp", "--vamp-eager", "--once", "--time", "5", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["vamp"] == {"padding": 0.005, "self_check": True, "lazy": False}


def test_the_default_self_check_covers_the_torso_a_head_and_base_list_leaves_to_vamp(tmp_path):
    # fetch.yaml, a state the meshes call colliding by the wrist against the torso (from a path
    # VAMP planned on the shipped Box set): every pair (the default) refuses it
    problem = write_problem(tmp_path, [], name="empty")
    q = [0.11684798635504846, 1.1070227249013587, 1.269076755523281, -0.11570417845136015, 1.7509078083449905,
         -0.23243970221311472, 1.61018611045353, 0.17447360363998296]
    r = probe("options", {"problem": str(problem), "states": [q],
                          "sides": {"default": [0.005, True], "head_base": [0.005, ["head_pan_link", "base_link"]],
                                    "torso": [0.005, ["torso_lift_link"]], "vamp_alone": [0.0, False]}})
    assert r["mesh"] == [False] and r["mesh_contact"] == ["torso_lift_link touches wrist_flex_link"]
    assert r["vamp_alone"] == [True] and r["head_base"] == [True], r
    assert r["default"] == [False] and r["torso"] == [False], r
    assert r["default_contact"] == ["torso_lift_link touches wrist_flex_link"]


def test_partial_extensions_keep_no_self_colliding_waypoint(tmp_path):
    """KPIECE1's family keeps an edge's last valid state as a waypoint. With the default self check
    that state must be self-free too, not only VAMP-free: MotionBenchMaker's box problem 21
    with the quickstart's tuned BKPIECE1 (seed 0) once gave paths with a waypoint where
    base_link touches wrist_flex_link on the meshes."""
    from hyperplan.problems.mbm_import import import_mbm

    import_mbm("fetch", tmp_path, class_name="box", robot_file=str(ROOT / "robots" / "fetch_mbm.yaml"), limit=25)
    problem = tmp_path / "box" / "problem0021.yaml"
    r = probe("waypoints", {"problems": [str(problem)]})["problem0021.yaml"]
    assert r["status"] == "exact" and r["valid"], r


def test_the_lazy_self_check_hands_over_only_mesh_valid_paths():
    """With the defaults (lazy) a run plans with VAMP alone first and checks its path on the meshes'
    verdicts; on the shipped Box problem 11, RRTConnect's first VAMP path (seed 0) collides on the
    meshes, so the run plans again and hands over a path the meshes accept. The eager self check,
    the same problem, plans once."""
    problem = str(ROOT / "scenes" / "generated" / "fetch" / "box" / "problem0011.yaml")
    r = probe("lazy", {"problem": problem, "sides": {"pad": [0.005, False, False], "lazy": [0.005, True, True],
                                                     "eager": [0.005, True, False]}})
    assert r["pad"]["status"] == "exact" and r["pad"]["valid"] is False and r["pad"]["replans"] == 0, r
    assert r["lazy"]["status"] == "exact" and r["lazy"]["valid"] is True and r["lazy"]["replans"] >= 1, r
    assert r["eager"]["status"] == "exact" and r["eager"]["replans"] == 0, r


def test_the_lazy_self_check_cuts_an_approximate_path_before_its_first_collision():
    """D_q's fallback: a run that ends unsolved hands over the planner's best partial path. Lazily
    that path was planned on VAMP alone, so it is cut before its first state the meshes' verdicts
    call colliding. The shipped Narrow problem 2, RRTConnect ending after 5,000 checks (so both
    sides stop at the same point of the same search): VAMP with padding alone leaves a path the
    meshes reject; the lazy default keeps its collision-free start, and its goal distance is that
    of the state it ends at."""
    problem = str(ROOT / "scenes" / "generated" / "fetch" / "narrow" / "problem0002.yaml")
    r = probe("lazy", {"problem": problem, "check_limit": 5000,
                       "sides": {"pad": [0.005, False, False], "lazy": [0.005, True, True]}})
    pad, lazy = r["pad"], r["lazy"]
    assert pad["status"] == lazy["status"] == "approximate", r
    assert pad["valid"] is False and lazy["valid"] is True, r
    cut = np.asarray(lazy["path"])
    np.testing.assert_array_equal(cut[:-1], np.asarray(pad["path"])[:len(cut) - 1])
    assert lazy["goal_distance"] == pytest.approx(float(np.linalg.norm(cut[-1] - np.asarray(lazy["goal"]))))
