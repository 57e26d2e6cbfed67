import numpy as np
import yaml

from hyperplan.robot.allowed import compute_allowed_pairs
from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from hyperplan.robot.models import models_dir
from tests.conftest import ROOT


def test_computed_pairs_stand_in_for_a_missing_srdf(tmp_path):
    text = (ROOT / "robots" / "fetch.yaml").read_text().replace("{models}", str(models_dir()))
    lines = [line for line in text.splitlines() if not line.startswith(("srdf:", "group:", "allowed_collisions:"))]
    bare = tmp_path / "fetch_bare.yaml"
    bare.write_text("\n".join(lines) + "\n")
    desc = load_robot(bare, require_allowed=False)
    pairs = compute_allowed_pairs(desc, samples=300, seed=0)
    flat = [p for v in pairs.values() for p in v]
    assert ["shoulder_lift_link", "shoulder_pan_link"] in flat  # adjacent links
    (tmp_path / "pairs.yaml").write_text(yaml.safe_dump({"allowed_collisions": flat}))
    bare.write_text(bare.read_text() + "allowed_collisions: pairs.yaml\n")
    computed = RobotModel(load_robot(bare)).checker([])
    srdf = RobotModel(load_robot(ROOT / "robots" / "fetch.yaml")).checker([])
    assert computed.is_valid(desc.home)
    qs = np.random.default_rng(5).uniform(desc.lower, desc.upper, size=(400, desc.dof))
    agree = np.mean([computed.is_valid(q) == srdf.is_valid(q) for q in qs])
    assert agree > 0.9  # the SRDF also disables never-colliding pairs, which we keep checking


def test_help_gives_the_steps_in_order(capsys):
    import pytest as _pytest
    from hyperplan.cli import main
    with _pytest.raises(SystemExit):
        main(["robot", "allowed-collisions", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    write, run, name = (text.index(s) for s in ("(1) write the robot YAML", "(2) run this command with --output",
                                                "(3) put allowed_collisions: allowed.yaml"))
    assert write < run < name
