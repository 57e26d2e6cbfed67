"""The ``hyperplan`` command line: parse, call, print.

Each command lives in its own module under :mod:`hyperplan.commands` with
``register(subparsers)`` (adds its parser and sets ``func``) so commands can
be added without touching this file. A :class:`~hyperplan.errors.UserError`
prints as one line and exits 2; a file-system write that failed mid-run
(:class:`~hyperplan.fsio.StorageError`, or any ``OSError``) prints as one
line naming the path and exits 4; ``--debug`` shows the traceback too.
SIGINT (Ctrl-C) exits 130 and SIGTERM 143, each with a line saying so,
after the same shutdown (workers stopped, every result stored kept).
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import signal
import sys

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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="hyperplan",
        description="Select and tune motion planners by hyperparameter optimization (BOHB over OMPL).")
    parser.add_argument("--version", action=_Version, help="show the version and the engine plans run on")
    parser.add_argument("--debug", action="store_true", help="show tracebacks for errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(sub)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where SIGINT's KeyboardInterrupt would be: the same clean-ups run."""


def _on_sigterm(signum, frame):
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    signal.signal(signal.SIGTERM, _on_sigterm)
    parser = build_parser()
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
