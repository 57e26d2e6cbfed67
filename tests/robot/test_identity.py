"""One robot identity: Baxter's two arm files are one robot, for across-classes too."""

from pathlib import Path

import pytest

from hyperplan.errors import UserError
from hyperplan.problems.sets import across_class_problems, within_class_problems
from hyperplan.robot.identity import robot_identity
from tests.conftest import ROOT

GENERATED = ROOT / "scenes" / "generated"
CLASSES = ("box", "shelf", "table", "tall", "narrow")


def test_the_two_baxter_arms_are_one_robot():
    left, right = robot_identity(ROOT / "robots" / "baxter_left.yaml"), robot_identity(ROOT / "robots" / "baxter_right.yaml")
    assert left == right == "baxter"
    assert robot_identity(ROOT / "robots" / "fetch.yaml") == "fetch"


def test_identity_defaults_to_the_name_and_is_checked(tmp_path):
    p = tmp_path / "r.yaml"
    p.write_text("name: arm7\nurdf: x.urdf\n")
    assert robot_identity(p) == "arm7"
    p.write_text("name: arm7\nidentity: [a, b]\n")
    with pytest.raises(UserError, match=r"r.yaml: identity: expected"):
        robot_identity(p)


class _Cfg:
    def __init__(self, problems):
        self.problems = [str(p) for p in problems]


def _classes(paths):
    return {Path(p).parent.name for p in paths}


@pytest.mark.parametrize("robot", ["fetch", "baxter"])
@pytest.mark.parametrize("cls", ["box", "shelf"])
def test_across_classes_holds_every_class_of_the_robot(robot, cls):
    training = [GENERATED / robot / cls / f"problem000{i}.yaml" for i in (1, 2, 3)]
    across = across_class_problems(_Cfg(training))
    # Baxter box plans with the right arm, the other classes with the left: still one robot
    assert _classes(across) == set(CLASSES)
    assert len(across) == 5 * 20 - 3
    assert all(f"/{robot}/" in p for p in across)
    within = within_class_problems(_Cfg(training))
    assert _classes(within) == {cls} and len(within) == 17


def test_a_mixed_baxter_row_counts_both_arms():
    training = [GENERATED / "baxter" / c / "problem0001.yaml" for c in ("box", "shelf", "table")]
    across = across_class_problems(_Cfg(training))
    assert len(across) == 97 and _classes(across) == set(CLASSES)
