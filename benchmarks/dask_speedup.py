"""Wall time of one small optimization on a localhost Dask cluster with 1 and with 2 workers.

    python benchmarks/dask_speedup.py [--brackets 2] [--min 0.1] [--max 0.3] [--seed 3]

The optimization is the one of ``tests/study/test_optimize.py`` (Fetch in the box
scene, Hyperband, loss L_q, budgets 0.1..0.3 s, 2 brackets: 6 evaluations).
For each cluster size a fresh ``dask scheduler`` and ``dask worker
--nthreads 1`` processes are started on 127.0.0.1 (not timed), then the
optimization runs twice: *cold* (each Dask worker starts its planner
subprocess and loads the robot and scene during its first job) and *warm*
(the same cluster again, new output: the loaded problems are reused). The
speedup is time(1 worker) / time(2 workers).

Measured on the 2-core development machine while other jobs kept its load
average at 6-10 (so noisy), three runs each; wall times of one run, then the
speedups of all three::

    defaults (6 evaluations)
    cold  1 worker  6.7 s   2 workers  3.8 s   speedup 1.76   (runs: 0.88, 1.76, 1.43)
    warm  1 worker  1.9 s   2 workers  1.4 s   speedup 1.36   (runs: 1.54, 1.36, 1.61)

    --brackets 3 --max 0.9 (20 evaluations, budgets 0.1..0.9 s)
    cold  1 worker 14.1 s   2 workers  9.7 s   speedup 1.46   (runs: 1.89, 1.46, 1.81)
    warm  1 worker  9.3 s   2 workers  4.7 s   speedup 1.97   (runs: 1.54, 1.97, 1.90)

A Hyperband bracket's promotions wait for its whole rung, so a small
schedule cannot keep two workers busy all the time; the cold runs also pay
for both workers loading the robot at once on two cores.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from hyperplan.study.config import load_config  # noqa: E402
from hyperplan.executors.dask import DaskExecutor  # noqa: E402
from hyperplan.executors.dask_cluster import LocalDaskCluster  # noqa: E402
from hyperplan.study.optimize import run_optimization  # noqa: E402

CONFIG = """
problems: [{problem}]
loss: L_q
budgets: {{min: {min}, max: {max}, eta: 3}}
optimizer: {{name: hyperband, seed: {seed}, brackets: {brackets}}}
space: speed.yaml
output: {output}
"""


def timed_run(config: Path, executor) -> tuple[float, int]:
    cfg = load_config(config)
    t0 = time.perf_counter()
    summary = run_optimization(cfg, executor=executor, say=lambda s: None, force_new=True)
    elapsed = time.perf_counter() - t0
    assert summary["finished"], "the optimization did not finish"
    from hyperplan.storage.store import open_store
    with open_store(cfg.output) as s:
        n = len(s.results(include_records=False))
    return elapsed, n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--brackets", type=int, default=2)
    ap.add_argument("--min", type=float, default=0.1)
    ap.add_argument("--max", type=float, default=0.3)
    ap.add_argument("--seed", type=int, default=3)
    args = ap.parse_args(argv)
    times: dict[tuple[str, int], float] = {}
    with tempfile.TemporaryDirectory(prefix="hyperplan-dask-bench-") as tmp:
        tmp = Path(tmp)
        for n in (1, 2):
            cluster = LocalDaskCluster(n, tmp / f"cluster{n}", env={"HYPERPLAN_CACHE": str(tmp / f"cache{n}")})
            try:
                address = cluster.start(timeout=120)
                executor = DaskExecutor(address, engine="auto")
                try:
                    for phase in ("cold", "warm"):
                        config = tmp / f"{phase}{n}.yaml"
                        config.write_text(CONFIG.format(
                            problem=ROOT / "scenes" / "problems" / "fetch_box.yaml", min=args.min, max=args.max,
                            seed=args.seed, brackets=args.brackets, output=tmp / f"out-{phase}{n}"))
                        elapsed, evaluations = timed_run(config, executor)
                        times[phase, n] = elapsed
                        print(f"{phase}  {n} worker(s): {elapsed:6.2f} s  ({evaluations} evaluations)", flush=True)
                finally:
                    executor.close()
            finally:
                cluster.stop()
    for phase in ("cold", "warm"):
        print(f"{phase}  1 worker {times[phase, 1]:5.1f} s   2 workers {times[phase, 2]:5.1f} s   "
              f"speedup {times[phase, 1] / times[phase, 2]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
