"""The robot's collision model (``collision: mesh | spheres``) through configs, jobs and engines."""

import pytest

from hyperplan.experiments.benchmark import BenchConfig, bench_run_config
from hyperplan.cli import main
from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.engines.vamp import VampOptions
from hyperplan.experiments.evaluate import evaluation_job_id, job_representation
from hyperplan.planning.job import PlanningJob
from hyperplan.study.runner import planning_job
from tests.conftest import ROOT
from tests.study.test_config import cfg as config_file


def cfg(tmp_path, extra=""):
    return load_config(config_file(tmp_path, extra))

def test_config_carries_the_collision_model_into_jobs(tmp_path):
    c = cfg(tmp_path, "collision: spheres\nengine: native\n")
    assert c.collision == "spheres"
    assert c.fingerprint_dict()["collision"] == "spheres"
    job = planning_job(c, {"planner": "RRTConnect"}, 1.0, "j")
    assert job.collision == "spheres" and PlanningJob.from_dict(job.to_dict()).collision == "spheres"
    # the default leaves fingerprints (and so resumable stores) as they were
    assert "collision" not in cfg(tmp_path).fingerprint_dict()

def test_bad_collision_model_is_a_one_line_error(tmp_path):
    with pytest.raises(UserError, match=r"c.yaml: collision: 'voxels' is not one of mesh, spheres"):
        cfg(tmp_path, "collision: voxels\n")
    with pytest.raises(UserError, match="collision: expected one of mesh, spheres"):
        PlanningJob(problems=["p"], planner="RRTConnect", collision="capsules")

def test_python_engine_refuses_spheres():
    from hyperplan.engines.python import PythonEngine  # here, so OMPL's wheel loads only when this test runs
    with pytest.raises(UserError, match="needs the native engine"):
        PythonEngine().prepare(str(ROOT / "scenes" / "problems" / "fetch_box.yaml"), collision="spheres")

def test_evaluationevaluation_job_ids_name_the_collision_model():
    mesh = evaluation_job_id("optimized", {"planner": "RRTConnect"}, "octomap", 0.02, 1.0, "p.yaml")
    spheres = evaluation_job_id("optimized", {"planner": "RRTConnect"}, "octomap", 0.02, 1.0, "p.yaml", "spheres")
    assert mesh != spheres and "octomap@0.02+spheres" in spheres
    assert evaluation_job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml", "mesh") == \
        evaluation_job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml")
    # OMPL log exports name a sphere job's problem after its variant; mesh jobs keep the bare name
    assert job_representation(spheres) == "octomap@0.02+spheres"
    assert job_representation(evaluation_job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml",
                                      "spheres")) == "mesh+spheres"
    assert job_representation(mesh) == "octomap@0.02" and job_representation(
        evaluation_job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml")) == ""

def test_evaluation_job_ids_name_vamps_options_unless_they_are_the_defaults():
    def jid(vamp):
        return evaluation_job_id("optimized", {"planner": "RRTConnect"}, "mesh", 0.02, 1.0, "p.yaml", "vamp", vamp)

    assert jid(None) == jid(VampOptions()) and "|mesh+vamp(lazy)|" in jid(None)
    # the stores made before the lazy self check (whose default was eager) resume as eager ones
    assert "|mesh+vamp|" in jid(VampOptions(lazy=False))
    unpadded, no_self, head_only = jid(VampOptions(0.0)), jid(VampOptions(self_check=False)), \
        jid(VampOptions(self_check=("head_pan_link",)))
    assert len({jid(None), unpadded, no_self, head_only, jid(VampOptions(lazy=False))}) == 5
    assert "padding=0," in unpadded and "self_check=False" in no_self and "self_check=head_pan_link" in head_only
    assert unpadded.endswith(",lazy)|t=1|p.yaml") and "lazy" not in no_self   # no self check: nothing is lazy
    assert job_representation(unpadded).startswith("mesh+vamp(padding=0")


def test_benchmark_plans_with_the_collision_model(tmp_path, capsys):
    rrt = [BenchConfig("RRTConnect", "RRTConnect", {})]
    bench = bench_run_config(rrt, [str(ROOT / "scenes" / "problems" / "fetch_box.yaml")], time=1.0,
                             output=tmp_path, engine="native", workers=1, collision="spheres")
    assert planning_job(bench, {"planner": "RRTConnect"}, 1.0, "j").collision == "spheres"
    assert bench_run_config(rrt, ["p.yaml"], time=1.0, output=tmp_path, engine="native", workers=1).collision == "mesh"
    assert main(["benchmark", str(ROOT / "scenes" / "problems" / "fetch_box.yaml"), "--collision", "spheres",
                 "--engine", "python", "--output", str(tmp_path / "b")]) == 2
    assert capsys.readouterr().err.strip() == ("hyperplan: error: --collision spheres: needs the native engine "
                                              "(--engine native), not python")
