"""docs/own-robot.md, "Tune your own robot", run as written: its files written where they say, its
commands run in order in a fresh folder, each exit status and every output line shown checked."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

PAGE = ROOT / "docs" / "own-robot.md"
FILE = re.compile(r"```(?:xml|yaml)\n(?:<!-- file: (?P<xml>\S+) -->|# file: (?P<yaml>\S+))\n(?P<body>.*?)```", re.S)
CONSOLE = re.compile(r"```console\n(?P<body>.*?)```", re.S)


def steps(text: str) -> list[tuple[str, int, list[str]]]:
    """(command, expected exit status, output lines shown) in page order."""
    out = []
    for block in CONSOLE.finditer(text):
        for line in block.group("body").splitlines():
            if line.startswith("$ "):
                code = re.search(r"# exits (\d+)", line)
                out.append((line[2:], int(code.group(1)) if code else 0, []))
            elif line.strip():
                out[-1][2].append(line)
    return out


def shown_in(expected: str, output: str) -> bool:
    """Whether one output line holds the pieces of ``expected`` (split at …) in order."""
    pieces = [p for p in expected.split("…")]
    for line in output.splitlines():
        at = 0
        for k, piece in enumerate(pieces):
            where = line.find(piece, at) if k else (0 if line.startswith(piece) else -1)
            if where < 0:
                break
            at = where + len(piece)
        else:
            if pieces[-1] == "" or line.endswith(pieces[-1]):
                return True
    return False


def test_steps_are_parsed():
    got = steps(PAGE.read_text())
    assert got[0][0].startswith("hyperplan robot check") and got[0][1] == 1
    assert any(c.startswith("hyperplan optimize") for c, _, _ in got)
    assert shown_in("a: … ms, length …", "a: solved 3 runs; median time 0.5 ms, length 2.1")
    assert not shown_in("a: … ms", "b a: 2 ms")


@pytest.mark.slow
def test_walkthrough_runs_as_written(tmp_path):
    text = PAGE.read_text()
    files = [(m.group("xml") or m.group("yaml"), m.group("body")) for m in FILE.finditer(text)]
    assert {"robots/arm5.urdf", "robots/arm5.srdf", "robots/arm5.yaml", "classes/cubby.yaml",
            "configs/arm5.yaml"} <= {f for f, _ in files}
    for rel, body in files:
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(body)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    for command, code, shown in steps(text):
        run = subprocess.run(["bash", "-c", command], cwd=tmp_path, env=env, capture_output=True, text=True,
                             timeout=600)
        output = run.stdout + run.stderr
        assert run.returncode == code, f"{command}: exit {run.returncode}\n{output[-3000:]}"
        for line in shown:
            assert shown_in(line, output), f"{command}: no line like {line!r} in\n{output[-3000:]}"
    assert (tmp_path / "arm5.png").stat().st_size > 10_000
    assert (tmp_path / "runs" / "arm5" / "report" / "report.html").is_file()
