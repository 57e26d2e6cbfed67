"""The ``hyperplan`` command line: parse, call, print.

Each command lives in its own module under :mod:`hyperplan.commands` with
``register(subparsers)`` (adds its parser and sets ``func``); :data:`COMMANDS`
lists them with their one-line summaries. Only the module of the command
being run is imported: the others pull in meshes, URDFs, OMPL and plotting,
seconds of imports that ``hyperplan --help`` or ``status`` should not pay. A :class:`~hyperplan.errors.UserError`
prints as one line and exits 2; a file-system write that failed mid-run
(:class:`~hyperplan.fsio.StorageError`, or any ``OSError``) prints as one
line naming the path and exits 4; ``--debug`` shows the traceback too.
SIGINT (Ctrl-C) exits 130 and SIGTERM 143, each with a line saying so,
after the same shutdown (workers stopped, every result stored kept).
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
from collections.abc import Iterable

from . import __version__, commands
from .errors import UserError
from .fsio import EXIT_STORAGE, StorageError, describe_os_error


class _Version(argparse.Action):
    """``--version``: the version, and which engine ``engine: auto`` resolves to."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        from .engines.describe import engine_registry  # runs a child process: keeps OMPL out of this one
        try:
            reg = engine_registry("auto")
            engine = f"engine: {reg.engine} ({len(reg.names())} planners)"
            if reg.engine != "native":
                engine += ("; the native engine is not built (apt-get install libompl-dev libfcl-dev "
                           "liboctomap-dev libeigen3-dev g++, then rerun bash setup.sh)")
        except (RuntimeError, UserError) as exc:
            engine = f"engine: unavailable ({exc})"
        print(f"hyperplan {__version__}; {engine}")
        parser.exit()


#: every command and its summary, in the order of a tuning session, then the helpers;
#: command ``a-b`` lives in :mod:`hyperplan.commands.a_b`
COMMANDS = {
    "optimize": "select and tune a planner for the config's problems (BOHB)",
    "evaluate": "the paper's Table I row: optimized vs baseline, octomaps, other problems of the class "
                "and of other classes",
    "plan": "run one planner configuration on one or more problems",
    "report": "Fig. 2 (sampled configurations), incumbent over time, and a Markdown/HTML report of a run",
    "status": "show a running or finished run's progress, incumbent, counts and failures",
    "export": "write a tuned configuration or a run's results in another tool's format",
    "benchmark": "benchmark planner configurations on problems (solved %%, times, lengths)",
    "portfolio": "select N configurations that run in parallel (first solution wins) minimise the loss; "
                 "--run races them",
    "table1": "the paper's Table I: optimize + evaluate every row of a grid folder (configs/paper), "
              "merged beside the published numbers; resumable",
    "planners": "list an engine's planners with their parameters (type, default, bounds) and projections",
    "problems": "generate problem sets from scene classes, or import MotionBenchMaker's",
    "show": "render a problem's scene with the robot at start and goal to a PNG",
    "robot": "robot description helpers",
    "fetch-models": "download the Fetch/Baxter models (MotionBenchMaker's) and VAMP's headers (collision: vamp, "
                    "built into the native engine) into the cache",
}


class _Commands:
    """The subparsers action as a command module sees it: its parser gets the summary of
    :data:`COMMANDS` as help and description, so the summary is written once."""

    def __init__(self, sub):
        self._sub = sub

    def add_parser(self, name: str, **kwargs):
        kwargs.setdefault("help", COMMANDS[name])
        kwargs.setdefault("description", COMMANDS[name].replace("%%", "%"))
        return self._sub.add_parser(name, **kwargs)


def command_module(name: str):
    return importlib.import_module(f"{commands.__name__}.{name.replace('-', '_')}")


def build_parser(full: Iterable[str] | None = None) -> argparse.ArgumentParser:
    """The parser; commands in ``full`` (default: all) get their own options, the others
    only their name and summary (enough for ``hyperplan --help``), so their modules are not imported."""
    parser = argparse.ArgumentParser(
        prog="hyperplan",
        description="Select and tune motion planners by hyperparameter optimization (BOHB over OMPL).")
    parser.add_argument("--version", action=_Version, help="show the version and the engine plans run on")
    parser.add_argument("--debug", action="store_true", help="show tracebacks for errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    full = set(COMMANDS if full is None else full)
    for name, summary in COMMANDS.items():
        if name in full:
            command_module(name).register(_Commands(sub))
        else:
            sub.add_parser(name, help=summary)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where SIGINT's KeyboardInterrupt would be: the same clean-ups run."""


def _on_sigterm(signum, frame):
    raise Terminated()


def invoked_command(argv: list[str]) -> str | None:
    """The command ``argv`` runs: its first word that is not an option (the top-level
    options take no value), if that names a command."""
    for arg in argv:
        if not arg.startswith("-"):
            return arg if arg in COMMANDS else None
    return None


def main(argv: list[str] | None = None) -> int:
    signal.signal(signal.SIGTERM, _on_sigterm)
    argv = sys.argv[1:] if argv is None else list(argv)
    command = invoked_command(argv)
    parser = build_parser([command] if command else [])
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except UserError as exc:
        if args.debug:
            raise
        print(f"hyperplan: error: {exc}", file=sys.stderr)
        return 2
    except (StorageError, OSError) as exc:
        if args.debug:
            raise
        text = str(exc) if isinstance(exc, StorageError) else describe_os_error(exc)
        print(f"hyperplan: error: {text}", file=sys.stderr)
        return EXIT_STORAGE
    except Terminated:
        print("hyperplan: terminated (SIGTERM); what was stored is kept, rerun the same command to resume",
              file=sys.stderr)
        return 143
    except KeyboardInterrupt:
        print("hyperplan: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
