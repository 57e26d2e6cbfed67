"""collision: vamp without an engine: robots matched by joint names, scenes as VAMP's shapes, config defaults."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hyperplan.engines.vamp import VampOptions, fitted_padding, match_robot, scene_arrays, vamp_unavailable
from hyperplan.errors import UserError
from hyperplan.geometry import Shape
from hyperplan.robot.collision import Obstacle
from hyperplan.scene.scene import Scene
from hyperplan.study.config import load_config, run_config_dict

ROOT = Path(__file__).resolve().parents[2]
FETCH = ["torso_lift_joint", "shoulder_pan_joint", "shoulder_lift_joint", "upperarm_roll_joint",
         "elbow_flex_joint", "forearm_roll_joint", "wrist_flex_joint", "wrist_roll_joint"]
LEFT = ["left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"]
RIGHT = [j.replace("left", "right") for j in LEFT]
ROBOTS = [{"name": "fetch", "joints": FETCH}, {"name": "baxter", "joints": LEFT + RIGHT}]


def test_a_robot_is_matched_by_its_joint_names_in_any_order():
    name, qindex, held = match_robot(list(reversed(FETCH)), {}, ROBOTS, "my_fetch")
    assert name == "fetch" and qindex == list(range(7, -1, -1)) and held == [0.0] * 8


def test_a_one_arm_robot_takes_the_other_arm_from_its_held_joints():
    other = {j: 0.1 * i for i, j in enumerate(RIGHT)}
    name, qindex, held = match_robot(RIGHT[:0] + LEFT, other, ROBOTS, "baxter_left")
    assert name == "baxter" and qindex == list(range(7)) + [-1] * 7
    assert held[7:] == [pytest.approx(0.1 * i) for i in range(7)]


def test_other_robots_are_refused_naming_them():
    with pytest.raises(UserError, match=r"robot stick .*none of VAMP's robots; vamp covers fetch, baxter"):
        match_robot(["j1", "j2"], {}, ROBOTS, "stick")
    with pytest.raises(UserError, match=r"right_s0.*neither planned nor held"):
        match_robot(LEFT, {}, ROBOTS, "baxter_left")


def test_engine_refusals_are_one_line():
    assert "python engine" in vamp_unavailable(None, "python")
    assert "not built" in vamp_unavailable({"built": False}, "native")
    assert "AVX2" in vamp_unavailable({"built": True, "cpu": False}, "native")
    assert vamp_unavailable({"built": True, "cpu": True, "robots": []}, "native") is None


def test_scene_shapes_in_the_base_frame():
    turn = np.eye(4)
    turn[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
    turn[:3, 3] = [1, 2, 3]
    scene = Scene("s", "s.yaml", [Obstacle("b", Shape("box", (0.2, 0.4, 0.6)), turn),
                                  Obstacle("c", Shape("cylinder", (0.1, 1.0)), turn),
                                  Obstacle("s", Shape("sphere", (0.3,)), turn)])
    a = scene_arrays(scene)
    assert np.allclose(a["cuboids"], [[1, 2, 3, 0, 1, 0, -1, 0, 0, 0, 0, 1, 0.1, 0.2, 0.3]])
    assert np.allclose(a["capsules"], [[1, 2, 3.5, 1, 2, 2.5, 0.1]])
    assert np.allclose(a["spheres"], [[1, 2, 3, 0.3]])
    assert a["points"].shape == (0, 3)


def test_scene_meshes_are_refused_unless_octomap():
    scene = Scene("s", "s.yaml", [Obstacle("bunny", Shape("mesh", (1.0, 1.0, 1.0)), np.eye(4))])
    with pytest.raises(UserError, match=r"mesh obstacle\(s\) bunny.*representation: octomap"):
        scene_arrays(scene)


def test_vamp_runs_revalidate_on_the_meshes_by_default(tmp_path):
    base = {"problems": [str(ROOT / "scenes" / "problems" / "fetch_box.yaml")], "loss": "L_q",
            "budgets": {"max": 1.0}, "output": str(tmp_path / "run")}
    for extra, want in (({}, None), ({"collision": "vamp"}, 1.0), ({"collision": "vamp", "validate_paths": False},
                                                                   None),
                        ({"collision": "vamp", "validate_paths": {"factor": 10}}, 10.0)):
        (tmp_path / "c.yaml").write_text(yaml.safe_dump({**base, **extra}))
        assert load_config(tmp_path / "c.yaml").validate_paths == want, extra


def test_padding_grows_every_shape_by_its_amount():
    scene = Scene("s", "s.yaml", [Obstacle("b", Shape("box", (0.2, 0.4, 0.6)), np.eye(4)),
                                  Obstacle("c", Shape("cylinder", (0.1, 1.0)), np.eye(4)),
                                  Obstacle("s", Shape("sphere", (0.3,)), np.eye(4))])
    a = scene_arrays(scene, padding=0.01)
    assert np.allclose(a["cuboids"][0, 12:], [0.11, 0.21, 0.31])
    assert np.isclose(a["capsules"][0, 6], 0.11) and np.isclose(a["spheres"][0, 3], 0.31)
    b = scene_arrays(scene, padding=[0.0, 0.02, 0.005])   # one pad per obstacle
    assert np.allclose(b["cuboids"][0, 12:], [0.1, 0.2, 0.3])
    assert np.isclose(b["capsules"][0, 6], 0.12) and np.isclose(b["spheres"][0, 3], 0.305)


def test_fitted_padding_shrinks_only_where_start_or_goal_would_collide():
    # "free" stands for VAMP on start and goal: the goal's fingers are 3 mm from the sphere
    scene = Scene("s", "s.yaml", [Obstacle("far", Shape("box", (0.2, 0.2, 0.2)), np.eye(4)),
                                  Obstacle("grasped", Shape("sphere", (0.05,)), np.eye(4))])

    def free(arrays):
        return not len(arrays["spheres"]) or arrays["spheres"][0, 3] < 0.05 + 0.003

    assert fitted_padding(scene, "mesh", 0.02, 0.01, free) == [0.01, 0.0025]
    assert fitted_padding(scene, "mesh", 0.02, 0.0, free) == 0.0


def test_vamp_options_in_the_run_config(tmp_path):
    base = {"problems": [str(ROOT / "scenes" / "problems" / "fetch_box.yaml")], "loss": "L_q",
            "budgets": {"max": 1.0}, "output": str(tmp_path / "run"), "collision": "vamp"}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(base))
    assert load_config(tmp_path / "c.yaml").vamp == VampOptions(0.005, True, True)
    for given, want in (({"padding": 0.0, "self_check": False}, VampOptions(0.0, False)),
                        ({"self_check": ["head_pan_link"]}, VampOptions(0.005, ("head_pan_link",))),
                        ({"lazy": False}, VampOptions(0.005, True, False))):
        (tmp_path / "c.yaml").write_text(yaml.safe_dump({**base, "vamp": given}))
        cfg = load_config(tmp_path / "c.yaml")
        assert cfg.vamp == want
        assert run_config_dict(cfg)["vamp"] == {"padding": want.padding, "self_check": (
            list(want.self_check) if isinstance(want.self_check, tuple) else want.self_check), "lazy": want.lazy}
    for bad in ({"padding": 0.6}, {"self_check": 3}, {"self_check": "all"}, {"margin": 0.01}, {"lazy": "yes"}):
        (tmp_path / "c.yaml").write_text(yaml.safe_dump({**base, "vamp": bad}))
        with pytest.raises(UserError, match="vamp"):
            load_config(tmp_path / "c.yaml")


def test_a_vamp_run_config_loads_with_another_collision_model_given(tmp_path):
    """evaluate RUN --collision mesh: a run tuned under VAMP, its configuration measured on the meshes."""
    base = {"problems": [str(ROOT / "scenes" / "problems" / "fetch_box.yaml")], "loss": "L_q",
            "budgets": {"max": 1.0}, "output": str(tmp_path / "run"), "collision": "vamp",
            "vamp": {"padding": 0.01, "self_check": False}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(base))
    cfg = load_config(tmp_path / "c.yaml", overrides={"collision": "mesh"})
    assert cfg.collision == "mesh" and cfg.vamp == VampOptions()
    assert "vamp" not in run_config_dict(cfg)
    assert load_config(tmp_path / "c.yaml", overrides={"collision": None}).vamp == VampOptions(0.01, False)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump({**base, "collision": "mesh"}))
    with pytest.raises(UserError, match="vamp: is for collision: vamp, not mesh"):   # in the file itself: refused
        load_config(tmp_path / "c.yaml")


def test_the_self_check_covers_every_pair_or_the_listed_links():
    assert VampOptions().self_links() is None          # every pair
    assert VampOptions(0.01, ("gripper_link",)).self_links() == ("gripper_link",)
