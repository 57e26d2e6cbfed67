"""Wall time of starting the CLI: ``hyperplan --help`` and ``hyperplan status``.

Each side is a fresh interpreter (startup cost is what a user waits for), run
``--repeats`` times, interleaved so machine load hits every side alike; the
median is printed. Sides:

* ``python -c pass``: the interpreter's own floor;
* ``eager``: import every command module, as the CLI did before its commands
  were imported lazily (what ``--help`` cost then);
* ``--help``: ``python -m hyperplan --help``;
* ``status``: ``python -m hyperplan status RUN`` on a tiny run store made here.

The ratio eager / ``--help`` is the saving of lazy imports.

Run: ``nice python benchmarks/cli_startup.py --repeats 10``
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

EAGER = ("import importlib, pkgutil, hyperplan.commands as c\n"
         "for m in pkgutil.iter_modules(c.__path__): importlib.import_module(c.__name__ + '.' + m.name)")


def make_run(folder: Path) -> Path:
    """A run store with one finished evaluation, so ``status`` reads real rows."""
    from hyperplan.storage.store import open_study

    run = folder / "run"
    config = {"problems": ["a.yaml"], "budgets": {"min": 1.0, "max": 9.0, "eta": 3},
              "optimizer": {"name": "hyperband", "seed": 0, "brackets": 1}, "space": {}, "engine": "native"}
    store = open_study(run, config)
    store.log_ask("j1", {"planner": "RRTConnect", "range": 2.0}, 1.0)
    store.log_result("j1", "SUCCESS", 0.4, {"a": 0.4}, [], 1.1, "w0")
    store.close()
    return run


def timed(cmd: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=10, help="runs of each side (default 10)")
    ap.add_argument("--module", default="hyperplan",
                    help="the module run with -m (default hyperplan; hyperplan.cli for a checkout "
                         "without hyperplan/__main__.py)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run = make_run(Path(tmp))
        sides = {"python -c pass": [sys.executable, "-c", "pass"],
                 "eager (all command modules)": [sys.executable, "-c", EAGER],
                 "hyperplan --help": [sys.executable, "-m", args.module, "--help"],
                 "hyperplan status RUN": [sys.executable, "-m", args.module, "status", str(run)]}
        for cmd in sides.values():  # warm the page cache and .pyc files
            timed(cmd)
        times: dict[str, list[float]] = {k: [] for k in sides}
        for _ in range(args.repeats):
            for name, cmd in sides.items():
                times[name].append(timed(cmd))
    med = {k: statistics.median(v) for k, v in times.items()}
    for name, t in med.items():
        print(f"{name:30s} median {t:.3f} s  (min {min(times[name]):.3f}, max {max(times[name]):.3f})")
    print(f"eager / --help: {med['eager (all command modules)'] / med['hyperplan --help']:.1f}x")


if __name__ == "__main__":
    main()
