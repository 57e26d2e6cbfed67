"""``hyperplan plan --json``: a summary by default, the run records on request."""

import json

from hyperplan.cli import main
from tests.conftest import ROOT

BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def test_json_summary_and_records(capsys):
    assert main(["plan", BOX, "--time", "0.5", "--json", "--engine", "python"]) in (0, 1)
    summary = json.loads(capsys.readouterr().out)
    (problem,) = summary["problems"].values()
    assert "records" not in problem
    assert problem["runs"] >= 1 and sum(problem["statuses"].values()) == problem["runs"]
    assert main(["plan", BOX, "--time", "0.5", "--json", "--records", "--engine", "python"]) in (0, 1)
    full = json.loads(capsys.readouterr().out)
    (problem,) = full["problems"].values()
    assert len(problem["records"]) == problem["runs"]
    assert {"status", "time", "length"} <= set(problem["records"][0])


def test_records_needs_json(capsys):
    assert main(["plan", BOX, "--records"]) == 2
    assert capsys.readouterr().err.strip() == "hyperplan: error: --records: only with --json"
