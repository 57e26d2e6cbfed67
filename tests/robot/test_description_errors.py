import pytest

from hyperplan.errors import UserError
from hyperplan.robot.description import load_robot
from tests.conftest import ROOT

FETCH = (ROOT / "robots" / "fetch.yaml").read_text()


def write(tmp_path, text):
    p = tmp_path / "robot.yaml"
    p.write_text(text.replace("{models}", "{models}"))
    return p


def test_unknown_joint_named(tmp_path):
    p = write(tmp_path, FETCH.replace("wrist_roll_joint]", "wrist_spin_joint]"))
    with pytest.raises(UserError, match=r"robot.yaml: joints: 'wrist_spin_joint' is not a joint of fetch.urdf"):
        load_robot(p)


def test_home_out_of_bounds(tmp_path):
    p = write(tmp_path, FETCH.replace("home: [0.1,", "home: [0.9,"))
    with pytest.raises(UserError, match=r"home: torso_lift_joint = 0.9 is outside"):
        load_robot(p)


def test_unknown_field(tmp_path):
    p = write(tmp_path, FETCH + "\ncolour: red\n")
    with pytest.raises(UserError, match=r"unknown field\(s\) colour"):
        load_robot(p)


def test_missing_other_joint_values(tmp_path):
    text = (ROOT / "robots" / "baxter_left.yaml").read_text()
    text = "\n".join(line for line in text.splitlines() if not line.startswith("other_joints"))
    with pytest.raises(UserError, match=r"other_joints: no value for movable joint\(s\) right_s0"):
        load_robot(write(tmp_path, text))


def test_missing_urdf_names_the_robot_file_and_field(tmp_path):
    p = write(tmp_path, FETCH.replace("{models}/fetch/fetch.urdf", str(tmp_path / "nowhere.urdf")))
    with pytest.raises(UserError, match=rf"robot.yaml: urdf: file {tmp_path / 'nowhere.urdf'} not found"):
        load_robot(p)


def test_group_not_in_the_srdf(tmp_path):
    p = write(tmp_path, FETCH.replace("group: arm_with_torso", "group: arm_with_tail"))
    with pytest.raises(UserError, match=r"robot.yaml: group: 'arm_with_tail' is not a group of .*fetch.srdf; "
                                        r"groups: .*arm_with_torso"):
        load_robot(p)


def test_continuous_on_a_limited_revolute_joint(tmp_path):
    p = write(tmp_path, FETCH.replace("continuous: [upperarm_roll_joint,", "continuous: [elbow_flex_joint, "
                                                                          "upperarm_roll_joint,"))
    with pytest.raises(UserError, match=r"robot.yaml: continuous: 'elbow_flex_joint' is limited to \[-2.251, 2.251\] "
                                        r"in the URDF \(less than a full turn\)"):
        load_robot(p)
    # the roll joints, clipped at +-3.14159 in Fetch's URDF, stay continuous
    assert load_robot(write(tmp_path, FETCH)).continuous == [False, False, False, True, False, True, False, True]
