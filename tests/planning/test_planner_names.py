"""Planner names in a space: unknown ones are errors naming the file; known ones an engine lacks are dropped."""

import pytest

from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.planning.names import KNOWN_PLANNERS
from hyperplan.planning.registry import python_registry
from tests.faults import cli, one_error_line, tiny_config

SPACE = """
name: mine
parameters:
  planner: {{type: categorical, choices: [{choices}], default: {default}}}
"""


def space_config(tmp_path, choices: str):
    (tmp_path / "mine.yaml").write_text(SPACE.format(choices=choices, default=choices.split(",")[0]))
    path = tiny_config(tmp_path)
    path.write_text(path.read_text().replace("space: speed.yaml", "space: mine.yaml"))
    return path


@pytest.mark.parametrize("name, hint", [("NoSuchPlanner", ""), ("rrtconnect", "did you mean 'RRTConnect'?")])
def test_unknown_planner_is_an_error_naming_the_space_file(tmp_path, name, hint):
    path = space_config(tmp_path, f"RRT, {name}")
    with pytest.raises(UserError) as err:
        load_config(path)
    text = str(err.value)
    assert text.startswith(f"{tmp_path / 'mine.yaml'}: parameters.planner.choices: unknown planner {name!r}")
    assert hint in text and "valid: ABITstar, AITstar" in text
    proc = cli("optimize", path, "--no-baseline")
    assert proc.returncode == 2 and "unknown planner" in one_error_line(proc.stderr)


def test_inline_space_names_the_config_file(tmp_path):
    path = tiny_config(tmp_path)
    path.write_text(path.read_text().replace(
        "space: speed.yaml", "space: {parameters: {planner: {type: categorical, choices: [RRT, Bogus], default: RRT}}}"))
    with pytest.raises(UserError, match=rf"^{path}: space.parameters.planner.choices: unknown planner 'Bogus'"):
        load_config(path)


def test_space_with_only_planners_this_engine_lacks_names_the_space_file(tmp_path):
    from hyperplan.study.optimize import restricted_space
    cfg = load_config(space_config(tmp_path, "SBL, STRIDE"))
    notes = []
    with pytest.raises(UserError, match=rf"^{tmp_path / 'mine.yaml'}: parameters.planner: the python engine has none "
                                        r"of this space's planners"):
        restricted_space(cfg, python_registry(), notes.append)


def test_known_planners_cover_both_engines():
    assert set(python_registry().names()) <= set(KNOWN_PLANNERS)
    from hyperplan.engines.describe import engine_registry   # asked of a child process
    native = engine_registry("auto")
    if native.engine != "native":
        pytest.skip("the native engine is not built")
    assert set(native.names()) <= set(KNOWN_PLANNERS)


def test_plan_time_errors_speak_of_time():
    from tests.faults import FETCH_BOX
    proc = cli("plan", FETCH_BOX, "--time", "0")
    assert proc.returncode == 2
    line = one_error_line(proc.stderr)
    assert "--time: expected a positive number of seconds" in line and "budget" not in line
