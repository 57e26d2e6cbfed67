"""hyperplan report on a tiny real run: Fig. 2, the incumbent plot, the Markdown/HTML report."""

import pytest

from hyperplan.cli import main
from hyperplan.experiments.report import (GREY, incumbent_series, load_results, planner_colours, planner_order,
                                          rounds, write_report)

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def run_dir(tiny_run_copy):
    return tiny_run_copy("report")


def test_results_rounds_and_planner_order(run_dir):
    rows = load_results(run_dir)
    assert len(rows) == 6
    assert all(r["time"] >= 0 for r in rows)
    # hyperband, 2 brackets: iteration 0 has rungs 0 (0.1 s) and 1 (0.3 s); iteration 1 one rung at 0.3 s
    assert [(i, k, round(b, 9)) for i, k, b in rounds(rows)] == [(0, 0, 0.1), (0, 1, 0.3), (1, 0, 0.3)]
    order = planner_order(rows)
    assert sum(n for _, n in order) == 6
    assert [n for _, n in order] == sorted((n for _, n in order), reverse=True)
    colours = planner_colours(rows, top=1)
    assert colours[order[0][0]] != GREY and all(colours[p] == GREY for p, _ in order[1:])
    series = incumbent_series(rows)
    for pts in series.values():
        losses = [loss for _, loss, _ in pts]
        assert losses == sorted(losses, reverse=True) and len(set(losses)) == len(losses)


def test_report_writes_pictures_and_text(run_dir, tmp_path, capsys):
    assert main(["report", str(run_dir), "--output", str(tmp_path / "r"), "--top", "2"]) == 0
    out = tmp_path / "r"
    for name in ("fig2.png", "incumbent.png"):
        data = (out / name).read_bytes()
        assert data.startswith(PNG) and len(data) > 5000
    md = (out / "report.md").read_text()
    assert "## Best configuration" in md and "![Fig. 2](fig2.png)" in md
    best = (run_dir / "best.yaml").read_text().split("\n")[0].split(": ")[1]
    assert f"**{best}" in md
    html = (out / "report.html").read_text()
    assert "<table>" in html and '<img src="fig2.png"' in html
    assert "fig2" in capsys.readouterr().out


def test_report_includes_table1_when_evaluated(run_dir, tmp_path):
    (run_dir / "evaluate").mkdir(exist_ok=True)
    (run_dir / "evaluate" / "table1.md").write_text("| problem class | x |\n| --- | --- |\n| box | 1 |\n")
    files = write_report(run_dir, tmp_path / "r2")
    assert "## Table I" in files["markdown"].read_text()


def test_report_user_errors(tmp_path, capsys):
    assert main(["report", str(tmp_path / "missing")]) == 2
    assert main(["report", str(tmp_path)]) == 2          # a folder without a store
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("hyperplan: error:") for line in err)
