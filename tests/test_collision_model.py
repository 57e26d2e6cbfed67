"""The robot's collision model (``collision: mesh | spheres``) through configs, jobs and engines."""

import pytest

from hyperplan.config import load_config
from hyperplan.errors import UserError
from hyperplan.evaluate import _job_id
from hyperplan.job import Job
from hyperplan.optimize import planning_job
from tests.conftest import ROOT
from tests.test_config import cfg as config_file


def cfg(tmp_path, extra=""):
    return load_config(config_file(tmp_path, extra))

def test_config_carries_the_collision_model_into_jobs(tmp_path):
    c = cfg(tmp_path, "collision: spheres\nengine: native\n")
    assert c.collision == "spheres"
    assert c.fingerprint_dict()["collision"] == "spheres"
    job = planning_job(c, {"planner": "RRTConnect"}, 1.0, "j")
    assert job.collision == "spheres" and Job.from_dict(job.to_dict()).collision == "spheres"
    # the default leaves fingerprints (and so resumable stores) as they were
    assert "collision" not in cfg(tmp_path).fingerprint_dict()

def test_bad_collision_model_is_a_one_line_error(tmp_path):
    with pytest.raises(UserError, match=r"c.yaml: collision: 'voxels' is not one of mesh, spheres"):
        cfg(tmp_path, "collision: voxels\n")
    with pytest.raises(UserError, match="collision: expected one of mesh, spheres"):
        Job(problems=["p"], planner="RRTConnect", collision="capsules")

def test_python_engine_refuses_spheres():
    from hyperplan.engines.python import PythonEngine
    with pytest.raises(UserError, match="needs the native engine"):
        PythonEngine().prepare(str(ROOT / "scenes" / "problems" / "fetch_box.yaml"), collision="spheres")

def test_evaluation_job_ids_name_the_collision_model():
    mesh = _job_id("optimized", {"planner": "RRTConnect"}, "octomap", 0.02, 1.0, "p.yaml")
    spheres = _job_id("optimized", {"planner": "RRTConnect"}, "octomap", 0.02, 1.0, "p.yaml", "spheres")
    assert mesh != spheres and "octomap@0.02+spheres" in spheres
    assert _job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml", "mesh") == \
        _job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml")
