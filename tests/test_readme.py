"""The README stays a front door: short, its links resolve, and every command it shows parses.

Commands are parsed with the real ``hyperplan`` argument parser, not run, so a
renamed option or command fails here before a reader meets it.
"""

import contextlib
import io
import re
import shlex

import pytest

from tests.conftest import ROOT

README = ROOT / "README.md"
MAX_LINES = 250
#: an inline code span holding a command
INLINE = re.compile(r"`(hyperplan [^`]+)`")
LINK = re.compile(r"\]\(([^)\s]+)\)")


def code_lines(text: str) -> list[str]:
    """Lines of indented and fenced code blocks, with backslash continuations joined."""
    out, fenced, pending = [], False, ""
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.startswith("    "):
            line = pending + line.strip()
            if line.endswith("\\"):
                pending = line[:-1] + " "
                continue
            pending = ""
            out.append(line)
    return out


def readme_commands() -> list[str]:
    text = README.read_text()
    found = [line for line in code_lines(text) if line.startswith("hyperplan ")]
    found += INLINE.findall(text)
    return list(dict.fromkeys(found))


def test_readme_is_short():
    n = len(README.read_text().splitlines())
    assert n <= MAX_LINES, f"README.md has {n} lines; move detail to a docs/ page (limit {MAX_LINES})"


def test_readme_shows_the_main_commands():
    cmds = readme_commands()
    assert any(c.startswith("hyperplan optimize configs/quickstart.yaml") for c in cmds)
    assert any(" --config " in c and c.startswith("hyperplan plan ") for c in cmds)
    assert any(c.startswith("hyperplan export moveit ") for c in cmds)
    text = README.read_text()
    assert "bash setup.sh" in text and "python -m pytest -q" in text


def test_readme_links_resolve():
    missing = []
    for target in LINK.findall(README.read_text()):
        if re.match(r"[a-z]+://|#|mailto:", target):
            continue
        path = (ROOT / target.split("#", 1)[0]).resolve()
        if not path.exists():
            missing.append(target)
    assert not missing, f"README.md links to files that do not exist: {missing}"


@pytest.fixture(scope="module")
def parser():
    from hyperplan.cli import build_parser
    return build_parser()


@pytest.mark.parametrize("command", readme_commands(), ids=lambda c: " ".join(c.split()[1:3]))
def test_readme_command_parses(parser, command):
    argv = shlex.split(command, comments=True)[1:]
    if "--version" in argv:                       # the action runs the engine probe; that it exists is enough
        assert "--version" in parser._option_string_actions
        return
    err = io.StringIO()
    try:
        with contextlib.redirect_stderr(err):
            args = parser.parse_args(argv)
    except SystemExit as exc:
        pytest.fail(f"README command does not parse: {command}\n{err.getvalue().strip()} (exit {exc.code})")
    assert getattr(args, "func", None), f"README command names no subcommand: {command}"
