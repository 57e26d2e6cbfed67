"""Record the tabular optimizer benchmark: real planning with the native engine.

For each table (three problems of one class), every configuration of a fixed
sample of ``configs/spaces/speed.yaml`` is planned once in speed mode at the
largest budget ``--max-budget`` seconds per problem. The run records (status,
solve time, goal distance of every run, in order) are kept, so the L_q loss
at any smaller budget can be derived from them (``benchmarks/optsuite/tabular.py``):
replaying the runs in order, a run whose solve time exceeds the time left
counts as the cut-off (unsolved) run.

``--check N`` also plans the first N configurations of the first table
directly at the two smaller Hyperband budgets, to compare the derived losses
with directly planned ones (stored in the same file, key ``direct``).

The stored data was made by (932 jobs, about 35 minutes with 2 workers,
69 planner-minutes on the shared 2-core machine; written under another
``--out`` name, then moved)::

    nice -n 10 python benchmarks/record_tabular.py --configs 300 --max-budget 1.5 --check 16 \
        --out benchmarks/data/tabular_speed.json.gz

Each (table, configuration) is written to a JSON-lines cache next to the
output as it finishes, so a killed recording resumes where it stopped.
"""

from __future__ import annotations

import argparse
import gzip
import json
import multiprocessing as mp
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hyperplan.study.best_config import split_config  # noqa: E402
from hyperplan.optimizers.space import SearchSpace  # noqa: E402

TABLES = {
    "fetch-shelf": [f"scenes/generated/fetch/shelf/problem000{i}.yaml" for i in (1, 2, 3)],
    "fetch-box": [f"scenes/generated/fetch/box/problem000{i}.yaml" for i in (1, 2, 3)],
    "baxter-box": [f"scenes/generated/baxter/box/problem000{i}.yaml" for i in (1, 2, 3)],
}

_ENGINE = None


def _plan(task):
    """One (table, config index, config, budget) in a worker process: compact run records."""
    global _ENGINE
    from hyperplan.engines import get_engine
    from hyperplan.planning.job import PlanningJob
    if _ENGINE is None:
        _ENGINE = get_engine("native")
    table, index, config, budget = task
    planner, params = split_config(dict(config))
    job = PlanningJob(problems=[str(ROOT / p) for p in TABLES[table]], planner=planner, params=params,
                      budget=budget, mode="speed")
    runs: dict[str, list] = {}
    t0 = time.perf_counter()
    for rec in _ENGINE.run(job):
        runs.setdefault(rec.problem, []).append([rec.status, round(rec.time, 6), rec.goal_distance])
    return {"table": table, "index": index, "budget": budget, "config": config, "runs": runs,
            "wall": time.perf_counter() - t0}


def sample_configs(space: SearchSpace, n: int, seed: int) -> list[dict]:
    rng = np.random.default_rng(seed)
    configs = [space.default_config()]
    while len(configs) < n:
        configs.append(space.sample(rng))
    return configs


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", type=int, default=150)
    ap.add_argument("--max-budget", type=float, default=1.0)
    ap.add_argument("--eta", type=int, default=3)
    ap.add_argument("--check", type=int, default=16, help="configs planned directly at smaller budgets")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tables", nargs="*", default=list(TABLES))
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks/data/tabular_speed.json.gz")
    args = ap.parse_args(argv)

    space = SearchSpace.load(ROOT / "configs/spaces/speed.yaml")
    configs = sample_configs(space, args.configs, args.seed)
    small = [args.max_budget / args.eta ** 2, args.max_budget / args.eta]
    tasks = [(t, i, c, args.max_budget) for i, c in enumerate(configs) for t in args.tables]
    tasks += [(args.tables[0], i, configs[i], b) for i in range(args.check) for b in small]
    cache = args.out.with_suffix("").with_suffix(".partial.jsonl")
    cache.parent.mkdir(parents=True, exist_ok=True)
    done = {}
    if cache.exists():
        for line in cache.read_text().splitlines():
            r = json.loads(line)
            done[(r["table"], r["index"], r["budget"])] = r
    todo = [t for t in tasks if (t[0], t[1], t[3]) not in done]
    print(f"{len(tasks)} jobs, {len(done)} cached, {len(todo)} to plan", flush=True)
    t0 = time.time()
    with mp.get_context("spawn").Pool(args.workers) as pool, open(cache, "a") as fh:
        for k, r in enumerate(pool.imap_unordered(_plan, todo)):
            fh.write(json.dumps(r) + "\n")
            fh.flush()
            done[(r["table"], r["index"], r["budget"])] = r
            if k % 20 == 0:
                print(f"  {k + 1}/{len(todo)} in {time.time() - t0:.0f}s", flush=True)
    data = {
        "command": "nice -n 10 python benchmarks/record_tabular.py " + " ".join(argv or sys.argv[1:]),
        "space": space.to_dict(), "max_budget": args.max_budget, "eta": args.eta,
        "loss": {"name": "L_q", "q": 0.7, "l_max": 100.0}, "engine": "native",
        "tables": {t: TABLES[t] for t in args.tables},
        "configs": configs,
        "records": {t: [done[(t, i, args.max_budget)]["runs"] for i in range(len(configs))]
                    for t in args.tables},
        "direct": [{"index": i, "budget": b, "runs": done[(args.tables[0], i, b)]["runs"]}
                   for i in range(args.check) for b in small],
    }
    with gzip.open(args.out, "wt") as fh:
        json.dump(data, fh, separators=(",", ":"))
    print(f"wrote {args.out} ({args.out.stat().st_size / 1e6:.2f} MB) in {time.time() - t0:.0f}s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
