"""``problems generate --valid-in``: instances valid under the other collision models too.

Every generation runs in a child process: it loads the native engine, and
tests of test_generate.py load the ompl wheel in this one (the two OMPLs
cannot share a process).
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from hyperplan.cli import main
from tests.conftest import vamp_available
from hyperplan.yamlio import load_yaml

ROOT = Path(__file__).resolve().parents[2]

# Checks each kept instance's start and goal under every model the manifest names, on the native engine.
CHECK = """
import json, sys
from pathlib import Path
import numpy as np
from hyperplan.engines.native import NativeEngine
from hyperplan.problems.problem import load_problem
engine, out = NativeEngine(), {}
for f in sorted(Path(sys.argv[1]).glob("problem*.yaml")):
    p = load_problem(str(f))
    for model in sys.argv[2:]:
        w = engine.state_checker(p.robot, p.other_joints, p.scene, model)
        out[f"{f.name} {model}"] = [bool(w.is_valid(np.asarray(q, dtype=float))) for q in (p.start, p.goal)]
print(json.dumps(out))
"""


needs_vamp = pytest.mark.skipif(not vamp_available(), reason="native engine without collision: vamp, or no AVX2")


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperplan", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=900)


def test_unknown_models_and_a_clash_with_the_solvability_check_are_one_line_errors(tmp_path, capsys):
    base = ["problems", "generate", "--robot", "fetch", "--class", "box", "--output", str(tmp_path / "x")]
    assert main([*base, "--valid-in", "spheres,capsules"]) == 2
    err = capsys.readouterr().err
    assert "--valid-in" in err and "unknown collision model 'capsules'" in err and "spheres, vamp" in err
    assert main([*base, "--valid-in", "vamp", "--check-solvable", "PRM"]) == 2
    assert "--valid-in none with --check-solvable" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


@needs_vamp
def test_by_default_the_set_is_checked_in_every_model_and_each_instance_is_valid_there(easy_class, tmp_path):
    out = tmp_path / "set"
    proc = _cli("problems", "generate", "--robot", "fetch", "--class", str(easy_class), "--count", "2", "--seed", "7",
                "--ik-restarts", "20", "--no-difficulty", "--output", str(out))
    assert proc.returncode == 0, proc.stderr
    m = load_yaml(out / "manifest.yaml")
    assert m["valid_in"] == ["mesh", "spheres", "vamp"]
    assert "--valid-in spheres,vamp" in m["command"]
    assert {"spheres_collision", "vamp_collision"} <= set(m["rejected"])
    check = subprocess.run([sys.executable, "-c", CHECK, str(out), "mesh", "spheres", "vamp"], cwd=ROOT,
                           capture_output=True, text=True, timeout=600)
    assert check.returncode == 0, check.stderr
    verdicts = json.loads(check.stdout.strip().splitlines()[-1])
    assert len(verdicts) == 6 and all(v == [True, True] for v in verdicts.values()), verdicts
    # none: the manifest says only the meshes were checked, and the command says none
    out2 = tmp_path / "meshes-only"
    proc = _cli("problems", "generate", "--robot", "fetch", "--class", str(easy_class), "--count", "2", "--seed", "7",
                "--ik-restarts", "20", "--no-difficulty", "--valid-in", "none", "--output", str(out2))
    assert proc.returncode == 0, proc.stderr
    m2 = load_yaml(out2 / "manifest.yaml")
    assert m2["valid_in"] == ["mesh"] and "--valid-in none" in m2["command"]


@needs_vamp
@pytest.mark.slow
def test_a_goal_vamp_calls_colliding_is_rejected_and_counted(tmp_path):
    """Baxter's table class, seed 0: attempt 14's goal passes the meshes and the octomap but VAMP's spheres
    call it colliding; with the vamp check that attempt is rejected, and the kept instances are valid there."""
    out = tmp_path / "table"
    proc = _cli("problems", "generate", "--robot", "baxter", "--class", "table", "--count", "3", "--seed", "0",
                "--ik-restarts", "30", "--max-attempts", "100", "--no-difficulty", "--output", str(out))
    assert proc.returncode == 0, proc.stderr
    m = load_yaml(out / "manifest.yaml")
    vamp = [r for r in m["rejections"] if r["reason"] == "vamp_collision"]
    assert m["rejected"]["vamp_collision"] == len(vamp) >= 1
    assert all(r["detail"].startswith(("start: ", "goal: ")) for r in vamp)
    check = subprocess.run([sys.executable, "-c", CHECK, str(out), "mesh", "vamp"], cwd=ROOT,
                           capture_output=True, text=True, timeout=600)
    assert check.returncode == 0, check.stderr
    assert all(v == [True, True] for v in json.loads(check.stdout.strip().splitlines()[-1]).values())
