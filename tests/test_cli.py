"""The command line's own conventions: help everywhere, workflow order, lazy imports, ``python -m``."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys

import pytest

from hyperplan.cli import COMMANDS, build_parser, invoked_command
from hyperplan.storage.store import open_study

#: what ``--help`` and ``status`` must not load: meshes, URDFs, OMPL, FCL, plotting, BOHB's SciPy, Dask
HEAVY = ("trimesh", "yourdfpy", "ompl", "fcl", "matplotlib", "scipy", "dask", "distributed",
         "hyperplan.engines")


def parsers(parser: argparse.ArgumentParser, path: str = "hyperplan"):
    """Every (command path, parser) under ``parser``, ``parser`` first."""
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, child in action.choices.items():
                yield from parsers(child, f"{path} {name}")


def test_every_option_and_command_has_help():
    missing = []
    for path, parser in parsers(build_parser()):
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                missing += [f"{path} {c.dest}" for c in action._choices_actions if not (c.help or "").strip()]
            elif action.help != argparse.SUPPRESS and not (action.help or "").strip():
                missing.append(f"{path} {'/'.join(action.option_strings) or action.dest}")
    assert not missing, "options without help: " + ", ".join(missing)


def test_commands_in_workflow_order_then_helpers():
    assert list(COMMANDS)[:4] == ["optimize", "evaluate", "plan", "report"]
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    assert list(sub.choices) == list(COMMANDS)      # the full parser lists them in the same order


def test_invoked_command_is_the_first_word():
    assert invoked_command(["--debug", "plan", "x.yaml", "--time", "1"]) == "plan"
    assert invoked_command(["--help"]) is None
    assert invoked_command(["nosuch", "plan"]) is None   # argparse reports the unknown command


#: runs ``python -m hyperplan ARGS`` and then prints the modules it loaded (-X importtime
#: misses those importlib.import_module loads, as the CLI loads its commands)
RUN_AND_LIST = """
import json, runpy, sys
sys.argv = ["hyperplan", *sys.argv[1:]]
try:
    runpy.run_module("hyperplan", run_name="__main__")
except SystemExit as exit:
    code = exit.code
print("\\nMODULES " + json.dumps({"code": code, "modules": sorted(sys.modules)}))
"""


def loaded_modules(*args: str) -> tuple[set[str], int, str]:
    """The modules ``python -m hyperplan ARGS`` loaded, its exit status and its output."""
    proc = subprocess.run([sys.executable, "-c", RUN_AND_LIST, *args], capture_output=True, text=True,
                          timeout=120)
    out, _, tail = proc.stdout.rpartition("\nMODULES ")
    assert tail, proc.stderr[-2000:]
    data = json.loads(tail)
    return set(data["modules"]), data["code"], out


def heavy(names: set[str]) -> list[str]:
    return sorted(n for n in names if any(n == h or n.startswith(h + ".") for h in HEAVY))


def test_help_imports_no_command_module():
    names, code, out = loaded_modules("--help")
    assert code == 0 and "optimize" in out
    assert heavy(names) == []
    assert not any(n.startswith("hyperplan.commands.") for n in names)


def test_status_imports_no_engine_or_plotting(tmp_path):
    store = open_study(tmp_path, {"problems": ["a.yaml"], "budgets": {"min": 1.0, "max": 9.0, "eta": 3},
                                  "optimizer": {"name": "hyperband", "seed": 0, "brackets": 1}, "space": {},
                                  "engine": "native"})
    store.log_ask("j1", {"planner": "RRTConnect", "range": 2.0}, 1.0)
    store.log_result("j1", "SUCCESS", 0.4, {"a": 0.4}, [], 1.1, "w0")
    store.close()
    names, code, out = loaded_modules("status", str(tmp_path))
    assert code == 0 and "1 of 13 evaluations finished" in out
    assert heavy(names) == []
    assert [n for n in names if n.startswith("hyperplan.commands.")] == ["hyperplan.commands.status"]


@pytest.mark.parametrize("args", [["--help"], ["plan", "--help"]])
def test_python_dash_m_hyperplan(args):
    proc = subprocess.run([sys.executable, "-m", "hyperplan", *args], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("usage: hyperplan" if args == ["--help"] else "usage: hyperplan plan")


def test_one_name_per_concept_old_names_still_parse():
    outputs, times = [], []
    for path, parser in parsers(build_parser()):
        for action in parser._actions:
            names = action.option_strings
            if {"--out", "--output"} & set(names):
                assert names[:2] == ["--output", "--out"] and action.dest == "output", (path, names)
                outputs.append(path)
            if {"--time", "--budget"} & set(names):
                assert names[:2] == ["--time", "--budget"] and action.dest == "time", (path, names)
                times.append(path)
    assert {"hyperplan optimize", "hyperplan export moveit", "hyperplan show", "hyperplan table1",
            "hyperplan robot allowed-collisions", "hyperplan problems generate"} <= set(outputs)
    assert {"hyperplan plan", "hyperplan benchmark", "hyperplan evaluate", "hyperplan portfolio"} <= set(times)
    p = build_parser()
    assert p.parse_args(["benchmark", "a.yaml", "--runs", "3"]).repeats == 3      # the old name, hidden
    assert p.parse_args(["benchmark", "a.yaml", "--repeats", "2"]).repeats == 2
    assert p.parse_args(["plan", "a.yaml", "--runs", "4"]).runs == 4              # convergence runs
    assert p.parse_args(["show", "a.yaml", "--out", "v.png"]).output == "v.png"
    assert p.parse_args(["evaluate", "run", "--budget", "5"]).time == 5.0


def test_the_cli_page_lists_every_command_in_order():
    from tests.conftest import ROOT
    text = (ROOT / "docs" / "cli.md").read_text()
    rows = re.findall(r"^\| `([a-z0-9-]+)` \|", text.split("## Commands", 1)[1].split("\n## ", 1)[0], re.M)
    assert rows == list(COMMANDS)


def test_every_command_module_is_listed():
    import pkgutil

    import hyperplan.commands
    modules = {m.name for m in pkgutil.iter_modules(hyperplan.commands.__path__)}
    assert modules == {name.replace("-", "_") for name in COMMANDS}
