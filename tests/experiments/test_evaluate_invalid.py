"""A problem whose start is free among the meshes but inside the octomap's voxels: evaluate's octomap
cells print N/A with the count, not a penalty that reads like a measurement, and status counts them."""

from hyperplan.cli import main
from tests.easy_run import write_easy_problems


def test_octomap_cells_with_invalid_problems_are_na_and_status_says_so(tmp_path, capsys):
    cfg = write_easy_problems(tmp_path)
    scene = tmp_path / "scene.yaml"
    # 5 cm from link1 at home: free as meshes, inside a 0.25 m voxel that also holds the arm
    scene.write_text(scene.read_text() + "  - {name: lamp, box: {size: [0.04, 0.04, 0.04]}, position: [0.12, 0.0, 0.4]}\n")
    best = tmp_path / "best.yaml"
    best.write_text("planner: RRTConnect\nparams: {range: 2.0}\n")
    out = tmp_path / "ev"
    assert main(["evaluate", "--config", str(best), "--run-config", str(cfg), "--resolution", "0.25",
                 "--output", str(out), "--workers", "2"]) == 0
    text = capsys.readouterr().out
    row = next(line for line in text.splitlines() if line.startswith("| ") and "RRTConnect" in line)
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[4] == "N/A (3/3 invalid)" and cells[5] == "N/A (3/3 invalid)"
    assert cells[2] not in ("N/A", "–") and float(cells[2]) < 0.1     # the mesh columns are measured
    assert "not plannable, so the column is N/A" in text
    assert main(["status", str(out)]) == 0
    status = capsys.readouterr().out
    assert "not plannable: 3 problem(s) with the start or goal in collision, in 6 job(s)" in status
    assert "failures: none" not in status
    assert "failures: no job failed, but the problems above could not be planned" in status
