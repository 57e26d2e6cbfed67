"""Each shared default is defined once, in hyperplan/constants.py (issue 34).

The check reads hyperplan/'s Python and C++ sources: a number equal to one of the
defaults, on a line (a logical line in Python) that names what it is for, outside
strings and comments, is a second definition. Docstrings, help texts and comments
may quote the values.
"""

from __future__ import annotations

import io
import re
import tokenize
from pathlib import Path

from hyperplan import constants

ROOT = Path(__file__).resolve().parents[1] / "hyperplan"

#: (value, what a line that sets it names)
RULES = {
    "SEGMENT_FRACTION": (constants.SEGMENT_FRACTION, re.compile(r"segment_fraction", re.I)),
    "OCTOMAP_RESOLUTION": (constants.OCTOMAP_RESOLUTION, re.compile(r"resolution", re.I)),
    "NA_THRESHOLD": (constants.NA_THRESHOLD, re.compile(r"threshold|\bna\b", re.I)),
    "Q": (constants.Q, re.compile(r"\bq\b|quantile", re.I)),
    "M": (constants.M, re.compile(r"\bm\b(?!\s*\[)|\bruns\b", re.I)),   # not a matrix's m[10]
    "VALIDATION_FACTOR": (constants.VALIDATION_FACTOR, re.compile(r"factor", re.I)),
    "PROJECTION_CELLS": (constants.PROJECTION_CELLS, re.compile(r"cells|projection", re.I)),
}


def _number(text: str) -> float | None:
    try:
        return float(text.rstrip("fFlLuU"))
    except ValueError:
        return None


def python_hits(source: str) -> list[tuple[int, str, str]]:
    """(line, constant, line text) of every default set by a number in Python source."""
    hits, numbers, names = [], [], []
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.NUMBER:
            numbers.append(tok)
        elif tok.type == tokenize.NAME:
            names.append(tok.string)
        elif tok.type == tokenize.STRING and tok.string.lstrip("rbuRBU").startswith(("'-", '"-')):
            names.append(tok.string.strip("'\"-").replace("-", "_"))  # an option's name: "--na-threshold"
        elif tok.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
            line = " ".join(names)
            for n in numbers:
                for name, (value, pattern) in RULES.items():
                    if _number(n.string) == value and pattern.search(line):
                        hits.append((n.start[0], name, n.line.strip()))
            numbers, names = [], []
    return hits


_CPP_NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d*)?(?:[eE][-+]?\d+)?[fFlLuU]?")


def cpp_hits(source: str) -> list[tuple[int, str, str]]:
    source = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group().count("\n"), source, flags=re.S)
    hits = []
    for i, raw in enumerate(source.splitlines(), 1):
        line = re.sub(r'"(?:\\.|[^"\\])*"', '""', raw.split("//")[0])
        for n in _CPP_NUMBER.findall(line):
            for name, (value, pattern) in RULES.items():
                if _number(n) == value and pattern.search(line):
                    hits.append((i, name, raw.strip()))
    return hits


def all_hits() -> list[str]:
    out = []
    for path in sorted(ROOT.rglob("*")):
        if path.name == "constants.py" or "build" in path.parts:
            continue
        if path.suffix == ".py":
            hits = python_hits(path.read_text())
        elif path.suffix in (".cpp", ".hpp", ".h", ".cc", ".hh"):
            hits = cpp_hits(path.read_text())
        else:
            continue
        out += [f"{path.relative_to(ROOT.parent)}:{line}: {name}: {text}" for line, name, text in hits]
    return out


def test_each_default_is_set_only_in_constants():
    assert all_hits() == []


def test_the_check_sees_assignments_and_defaults_but_not_text():
    py = ('SEGMENT = 1\n'
          'segment_fraction: float = 0.005\n'
          'def f(resolution: float = 0.02, threshold=600): pass\n'
          'p.add_argument("--q", type=float,\n'
          '               default=0.7, help="quantile (default 0.7)")\n'
          'job = Job(validation_factor=x or 10.0)\n'
          '"""docstring: segment_fraction 0.005, resolution 0.02"""\n'
          'x = 0.005  # a time slice, not a segment fraction\n'
          'y = 0.7 * depth  # segment_fraction 0.005 in a comment\n'
          'cells = [span / 20.0 for span in ranges]\n')
    assert [(line, name) for line, name, _ in python_hits(py)] == [
        (2, "SEGMENT_FRACTION"), (3, "OCTOMAP_RESOLUTION"), (3, "NA_THRESHOLD"), (5, "Q"),
        (6, "VALIDATION_FACTOR"), (10, "PROJECTION_CELLS")]
    cpp = ('double segment_fraction = 0.005;\n'
           'double segment_fraction = 0.0;  // 0.005 by default\n'
           '/* resolution 0.02 */ double r = 1;\n'
           'const char* s = "segment_fraction 0.005";\n'
           'cells.push_back((upper[j] - lower[j]) / 20.0);\n')
    assert [(line, name) for line, name, _ in cpp_hits(cpp)] == [(1, "SEGMENT_FRACTION"), (5, "PROJECTION_CELLS")]


def test_old_names_still_name_the_constants():
    from hyperplan.planning import job
    from hyperplan.study import losses
    from hyperplan.experiments import tables
    from hyperplan.planning import validation

    assert job.DEFAULT_OCTOMAP_RESOLUTION == constants.OCTOMAP_RESOLUTION
    assert job.PlanningJob(problems=["p"], planner="RRT").segment_fraction == constants.SEGMENT_FRACTION
    assert validation.DEFAULT_SEGMENT_FRACTION == constants.SEGMENT_FRACTION
    assert validation.DEFAULT_FACTOR == constants.VALIDATION_FACTOR
    assert tables.NA_THRESHOLD == constants.NA_THRESHOLD
    assert (losses.DEFAULT_Q, losses.DEFAULT_M) == (constants.Q, constants.M)
