"""plan --validate tells its own cost: progress past a few seconds, and its total, outside the budget."""

import io

import pytest

from hyperplan.cli import main
from hyperplan.planning.validation_cost import ValidationProgress


def test_progress_lines_start_past_the_quiet_time():
    out = io.StringIO()
    p = ValidationProgress(out)
    for _ in range(20):
        p(None, [{"seconds": 0.1}])
    assert out.getvalue() == ""                      # 2 s of validation: quiet
    for _ in range(20):
        p(None, [{"seconds": 0.1}])
    assert out.getvalue().startswith("re-validating: 30 solutions so far, 3.0 s (outside the budget)")
    p(None, None)                                    # an unsolved run is not re-validated
    assert p.solutions == 40
    assert p.summary(0.5, 2).startswith("re-validation: 40 solution(s) in 4.0 s, outside the budget "
                                        "(t = 0.5 s per problem x 2 problem(s) of planning)")


@pytest.mark.slow
def test_plan_validate_prints_its_time(easy_run, capsys):
    problem = str(easy_run[0].parent / "reach1.yaml")
    assert main(["plan", problem, "--time", "0.05", "--once", "--validate"]) == 0
    out = capsys.readouterr().out
    assert "re-validation: 1 solution(s) in " in out and "outside the budget" in out
