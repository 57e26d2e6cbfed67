"""``hyperplan benchmark`` on real problems (Python engine, short limits): tables, resume, invalid problems."""

import csv

import pytest

import yaml

from hyperplan.cli import main
from hyperplan.storage.store import open_store
from tests.conftest import ROOT

PROBLEMS = ROOT / "scenes" / "problems"


def make_problems(tmp_path):
    box = tmp_path / "box"
    box.mkdir()
    text = (PROBLEMS / "fetch_box.yaml").read_text().replace("../../robots", str(ROOT / "robots")).replace(
        "../box.yaml", str(ROOT / "scenes" / "box.yaml"))
    (box / "problem0001.yaml").write_text(text)
    # the goal as start, moved into the box's wall: invalid, recorded, not fatal
    bad = text.replace("id: fetch-box-nominal", "id: fetch-box-bad").replace("start: home", "start: [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]")
    (box / "problem0002.yaml").write_text(bad)
    return box


def test_benchmark_tables_resume_and_invalid(tmp_path, capsys):
    box = make_problems(tmp_path)
    cfg = tmp_path / "tuned.yaml"
    cfg.write_text("planner: RRTConnect\nparams: {range: 1.5}\n")
    out = tmp_path / "bench"
    argv = ["benchmark", str(box), "--config", str(cfg), "--planner", "RRT", "--param", "range=2",
            "--repeats", "2", "--time", "0.5", "--engine", "python", "--workers", "2", "--output", str(out)]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "invalid problem" in text and "problem0002.yaml" in text
    assert "4 new run(s) of 4" in text
    with open_store(out) as store:
        rows = store.results()
    assert sorted(r["job_id"] for r in rows) == [
        "RRT/fetch-box-nominal/0", "RRT/fetch-box-nominal/1", "tuned/fetch-box-nominal/0", "tuned/fetch-box-nominal/1"]
    assert {r["config"]["planner"] for r in rows} == {"RRT", "RRTConnect"}
    invalid = yaml.safe_load((out / "invalid.yaml").read_text())
    assert [i["id"] for i in invalid] == ["fetch-box-bad"] and "start" in invalid[0]["reason"]
    with open(out / "benchmark.csv") as fh:
        table = list(csv.DictReader(fh))
    solved = {r["configuration"]: int(r["solved"]) for r in table if r["problem"] == "fetch-box-nominal"}
    expect = {}
    for r in rows:
        expect.setdefault(r["job_id"].split("/")[0], 0)
        expect[r["job_id"].split("/")[0]] += r["records"][0]["status"] == "exact"
    assert solved == expect
    assert [r["invalid"] != "" for r in table if r["problem"] == "fetch-box-bad"] == [True, True]
    md = (out / "benchmark.md").read_text()
    assert "| tuned | box | 1 |" in md and "Invalid problems (1)" in md
    assert (out / "benchmark.png").stat().st_size > 1000
    # resumed: nothing re-run
    assert main(argv) == 0
    assert "0 new run(s) of 4" in capsys.readouterr().out
    # a different set-up is refused, with the difference named
    assert main([*argv[:-2], "--time", "0.6", "--output", str(out)]) == 2
    assert "time" in capsys.readouterr().err


def test_bad_input(tmp_path, capsys):
    box = make_problems(tmp_path)
    assert main(["benchmark", str(box), "--config", str(tmp_path / "missing.yaml")]) == 2
    assert capsys.readouterr().err.strip() == f"hyperplan: error: {tmp_path / 'missing.yaml'}: file not found"
    assert main(["benchmark", str(box), "--planner", "RRTConnect", "--param", "rnage=1", "--engine", "python"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'rnage'" in err[0] and "valid: " in err[0]
    bad = tmp_path / "bad.yaml"
    bad.write_text("planner: RRTConnect\nparams: {rnage: 1}\n")
    assert main(["benchmark", str(box), "--config", str(bad), "--engine", "python"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"hyperplan: error: {bad}: params: planner RRTConnect has no")
    bad.write_text("planner: RRTConect\n")
    assert main(["benchmark", str(box), "--config", str(bad), "--engine", "python"]) == 2
    assert capsys.readouterr().err.startswith(f"hyperplan: error: {bad}: planner: the python engine has no planner")
    assert main(["benchmark", str(tmp_path / "nowhere")]) == 2
    assert "no such problem file or folder" in capsys.readouterr().err
    assert main(["benchmark", str(box), "--repeats", "0"]) == 2


@pytest.mark.slow   # starts a scheduler and a worker: about a minute on a loaded machine
def test_benchmark_on_a_dask_cluster(tmp_path, capsys):
    pytest.importorskip("distributed")
    from hyperplan.executors.dask_cluster import LocalDaskCluster
    box = make_problems(tmp_path)
    cluster = LocalDaskCluster(1, tmp_path / "cluster", env={"HYPERPLAN_CACHE": str(tmp_path / "cache")})
    try:
        address = cluster.start(timeout=60)
        out = tmp_path / "bench"
        assert main(["benchmark", str(box), "--repeats", "2", "--time", "0.3", "--engine", "python",
                     "--dask-scheduler", address, "--output", str(out)]) == 0
        assert "2 new run(s) of 2" in capsys.readouterr().out
    finally:
        cluster.stop()
    with open_store(out) as store:
        rows = store.results()
    assert sorted(r["job_id"] for r in rows) == ["RRTConnect/fetch-box-nominal/0", "RRTConnect/fetch-box-nominal/1"]
    assert all(r["status"] == "SUCCESS" and r["worker"].startswith("tcp://") for r in rows)
    assert (tmp_path / "cache" / "bundles").is_dir()
