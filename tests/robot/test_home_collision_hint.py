"""An SRDF without disable_collisions (allowed_collisions: srdf by default): adjacent links touch at
home. show, plan and optimize say so and name the command that fixes it."""


from hyperplan.cli import main
from tests.robot.small_arm import write_small_arm


def problem(tmp_path):
    robot = write_small_arm(tmp_path)
    (tmp_path / "scene.yaml").write_text(
        "objects:\n  - {name: post, box: {size: [0.05, 0.05, 0.4]}, position: [0.5, 0.3, 0.2]}\n")
    path = tmp_path / "reach.yaml"
    path.write_text(f"id: reach\nrobot: {robot.name}\nscene: scene.yaml\nstart: home\n"
                    "goal: [1.0, 0.5, 0.5, 0.0]\n")
    return robot, path


def test_plan_reports_the_touching_links_and_the_fix(tmp_path, capsys):
    robot, path = problem(tmp_path)
    assert main(["plan", str(path), "--time", "0.2", "--engine", "python"]) == 3
    captured = capsys.readouterr()
    assert "start: INVALID_START: the start state is in collision (base_link touches link1)" in captured.err
    assert "small_arm.srdf has no disable_collisions" in captured.err
    assert f"hyperplan robot allowed-collisions {robot}" in captured.err
    assert "no problem could be planned: every start or goal is in collision (see above)" in captured.out


def test_show_warns(tmp_path, capsys):
    _, path = problem(tmp_path)
    assert main(["show", str(path), "--out", str(tmp_path / "view.png")]) == 0
    err = capsys.readouterr().err
    assert "warning:" in err and "base_link touches link1" in err and "robot allowed-collisions" in err


def test_optimize_refuses_with_the_hint(tmp_path, capsys):
    _, path = problem(tmp_path)
    cfg = tmp_path / "run.yaml"
    cfg.write_text("problems: [reach.yaml]\nloss: L_q\nbudgets: {min: 0.1, max: 0.1}\nengine: python\n"
                   "workers: 1\noutput: out\n")
    assert main(["optimize", str(cfg)]) == 2
    err = capsys.readouterr().err
    assert "start: the start state is in collision (base_link touches link1)" in err
    assert "robot allowed-collisions" in err
