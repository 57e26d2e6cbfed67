"""``hyperplan robot check`` and MoveIt-style SRDF groups, on a small robot of our own."""

import subprocess
import sys

import pytest

from hyperplan.cli import main
from hyperplan.errors import UserError
from hyperplan.robot.description import load_robot
from tests.robot.small_arm import write_small_arm


def test_group_with_fixed_and_repeated_joints_is_accepted_with_notes(tmp_path):
    desc = load_robot(write_small_arm(tmp_path, disabled=True))
    assert desc.joints == ["joint1", "joint2", "joint3", "joint4"]
    assert any("skipped fixed joint(s) world_joint, tool_joint" in n for n in desc.notes)
    assert any("joint2 listed more than once" in n for n in desc.notes)


def test_group_errors_name_the_group_and_the_joint(tmp_path):
    robot = write_small_arm(tmp_path, disabled=True)
    srdf = tmp_path / "urdf" / "small_arm.srdf"
    srdf.write_text(srdf.read_text().replace('<joint name="joint4"/>', '<joint name="joint9"/>'))
    with pytest.raises(UserError) as err:
        load_robot(robot)
    text = str(err.value)
    assert "small_arm.yaml: group: group 'arm': joint 'joint9' is not a joint of small_arm.urdf" in text
    assert "joints:" not in text.split("(")[0]   # the user wrote no joints: field; it is not blamed


def test_chain_groups_and_subgroups(tmp_path):
    robot = write_small_arm(tmp_path, disabled=True)
    srdf = tmp_path / "urdf" / "small_arm.srdf"
    text = srdf.read_text()
    start, end = text.index("  <group"), text.index("</group>") + len("</group>\n")
    srdf.write_text(text[:start] + '  <group name="lower"><chain base_link="world" tip_link="link2"/></group>\n'
                    '  <group name="arm"><group name="lower"/><joint name="joint3"/><joint name="joint4"/></group>\n'
                    + text[end:])
    assert load_robot(robot).joints == ["joint1", "joint2", "joint3", "joint4"]


def test_explicit_joints_listed_twice_names_the_joint(tmp_path):
    robot = write_small_arm(tmp_path, disabled=True,
                            robot_extra="joints: [joint1, joint2, joint3, joint2]\n")
    robot.write_text(robot.read_text().replace("home: [0.0, 0.0, 0.0, 0.0]", "home: [0, 0, 0, 0]"))
    with pytest.raises(UserError, match=r"joints: 'joint2' is listed twice"):
        load_robot(robot)


def test_check_reports_meshes_joints_segment_and_home_collision(tmp_path, capsys):
    robot = write_small_arm(tmp_path)
    png = tmp_path / "robot.png"
    assert main(["robot", "check", str(robot), "--output", str(png)]) == 1   # home in collision
    out = capsys.readouterr().out
    assert f"link3: package://small_arm_meshes/meshes/link3.stl -> {tmp_path}/small_arm_meshes/meshes/link3.stl " \
           "[robot YAML packages]" in out
    assert "0: joint1  revolute   [-3.1000, +3.1000] rad, limited" in out
    # extent = |(6.2, 4, 5, 6.2)| = 10.86 rad; 0.005 of it
    assert "segment fraction 0.005: motions are checked every 0.05429 rad" in out
    assert "home: IN COLLISION: base_link touches link1; link1 touches link2" in out
    assert "small_arm.srdf has no disable_collisions" in out
    assert f"hyperplan robot allowed-collisions {robot} --output {tmp_path}/allowed.yaml" in out
    assert png.stat().st_size > 10_000
    from matplotlib.image import imread
    img = imread(png)
    red = (img[..., 0] > 0.6) & (img[..., 1] < 0.3) & (img[..., 2] < 0.3)
    assert red.sum() > 500          # the touching links drawn red


def test_check_after_allowed_collisions_says_home_is_free(tmp_path):
    robot = write_small_arm(tmp_path)
    allowed = tmp_path / "allowed.yaml"
    assert main(["robot", "allowed-collisions", str(robot), "--samples", "200", "--out", str(allowed)]) == 0
    robot.write_text(robot.read_text() + "allowed_collisions: allowed.yaml\n")
    run = subprocess.run([sys.executable, "-m", "hyperplan.cli", "robot", "check", str(robot),
                          "--segment-fraction", "0.001"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "home: collision-free" in run.stdout
    assert "every 0.01086 rad" in run.stdout
    assert "allowed collisions: 4 pair(s) from file" in run.stdout


@pytest.mark.slow   # fitting even this small arm's spheres from an empty cache takes half a minute
def test_robot_spheres_fits_once_then_reads_the_cache(tmp_path, monkeypatch, capsys):
    robot = write_small_arm(tmp_path)
    robot.write_text(robot.read_text() + "allowed_collisions: srdf\n")
    monkeypatch.setenv("HYPERPLAN_CACHE", str(tmp_path / "cache"))
    assert main(["robot", "spheres", str(robot)]) == 0
    first = capsys.readouterr()
    assert "fitting the sphere model of" in first.err
    assert list((tmp_path / "cache" / "spheres").glob("*.npz"))
    assert main(["robot", "spheres", str(robot)]) == 0
    second = capsys.readouterr()
    assert "fitting" not in second.err                     # read from the cache, not refitted
    count = first.out.split(": ", 1)[1].split(" spheres")[0]
    assert int(count.split(", ")[1]) > 0 and count in second.out


def test_robot_spheres_of_a_missing_file_is_one_line(tmp_path, capsys):
    assert main(["robot", "spheres", str(tmp_path / "nope.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.yaml" in err[0]
