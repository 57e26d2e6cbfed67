"""The optimizer benchmark suite: HyperPlan's BOHB, Hyperband and random search
against HpBandSter's BOHB, Optuna (TPE + Hyperband pruner) and SMAC3, side by side.

Problems (``benchmarks/optsuite``): seven synthetic conditional planner-like
problems (:mod:`optsuite.problems`) and three tables of real planning with
the native engine (:mod:`optsuite.tabular`). Every optimizer gets the same
budget: the cost of ``--iterations`` Hyperband iterations (budgets
``min..max``, eta 3). Hyperband and both BOHBs run that schedule; random
search runs ``floor(total / max)`` configurations at the largest budget;
Optuna and SMAC run trials until the total is spent (every evaluation costs
its budget: planning is not resumable). The regret is the noise-free loss of
the incumbent (best loss at the largest budget evaluated) minus the optimum.

Results are cached per (problem, optimizer, seed) in ``--cache`` (JSON
lines), so an interrupted run resumes and ``--report`` prints from the cache.

Run::

    nice -n 10 python benchmarks/optimizer_suite.py --seeds 50           # compute + table
    python benchmarks/optimizer_suite.py --seeds 50 --report --png docs/images/optimizer_suite.png

Peers need the ``bench`` extra (``pip install -e '.[bench]'``); a peer that
is not installed is skipped with a note. Optimizer specs may carry BOHB
settings, e.g. ``bohb[min_bandwidth=0.001;random_fraction=0.333]``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from optsuite.drivers import code_digest, confirm_of, parse_spec, run_ours, schedule_cost, trace  # noqa: E402
from optsuite.problems import SYNTHETIC, make_synthetic  # noqa: E402

TABLES = ["fetch-shelf", "fetch-box", "baxter-box"]
PROBLEMS = list(SYNTHETIC) + [f"tab-{t}" for t in TABLES]
OURS = ("bohb", "bohb-old", "hyperband", "random")
PEERS = ("hpbandster", "optuna", "smac")
DEFAULT_OPTIMIZERS = ["bohb", "hyperband", "random", "hpbandster", "optuna", "smac", "bohb-old"]
GRID = np.linspace(0.0, 1.0, 41)[1:]


def make_problem(name: str, seed: int):
    if name.startswith("tab-"):
        from optsuite.tabular import Tabular
        return Tabular(name[4:])
    return make_synthetic(name, seed)


def settings_for(problem, iterations: int) -> dict:
    return {"min_budget": problem.min_budget, "max_budget": problem.max_budget, "eta": 3,
            "iterations": iterations}


def run_one(problem_name: str, spec: str, seed: int, iterations: int) -> dict:
    problem = make_problem(problem_name, seed)
    settings = settings_for(problem, iterations)
    name, kw = parse_spec(spec)
    t0 = time.process_time()
    if name in OURS:
        evals = run_ours(name, problem, seed, settings, kw)
    else:
        from optsuite import peers
        evals = peers.RUNNERS[name](problem, seed, settings, **kw)
    cpu = time.process_time() - t0
    total = schedule_cost(space=problem.space, **settings)
    tr = trace(evals, problem, confirm_of(name, kw))
    # the regret on a grid of budget fractions (last value at or before each point)
    costs = np.array([c for c, _ in tr])
    regrets = np.array([r for _, r in tr])
    grid = []
    for g in GRID:
        k = np.searchsorted(costs, g * total * problem_cost_unit(problem), side="right") - 1
        grid.append(float(regrets[k]) if k >= 0 else math.nan)
    return {"seed": seed, "final": float(regrets[-1]), "grid": grid, "evaluations": len(evals),
            "cost": float(costs[-1]), "cpu": cpu}


def problem_cost_unit(problem) -> float:
    """Planner-seconds per budget unit (tabular jobs plan every problem of the table)."""
    return float(getattr(problem, "n_problems", 1))


def cache_file(cache: Path, problem: str, spec: str, iterations: int) -> Path:
    """Results are kept per code version (:func:`code_digest`: a peer's leaves out our BOHB) and, for a
    tabular problem, per recorded table and noise model (its data's digest): re-recording it must not mix
    old results with new ones."""
    folder = problem
    if problem.startswith("tab-"):
        from optsuite.tabular import data_digest
        folder = f"{problem}@{data_digest()}"
    peer = parse_spec(spec)[0] in PEERS
    return cache / f"it{iterations}@{code_digest(peer)}" / folder / f"{spec}.jsonl"


def load_cache(path: Path) -> dict[int, dict]:
    out = {}
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue        # a line cut by a kill: that seed is run again
            out[r["seed"]] = r
    return out


def available(spec: str) -> bool:
    name, _ = parse_spec(spec)
    if name in OURS:
        return True
    from optsuite import peers
    return peers.available(name)


def compute(args) -> None:
    for problem in args.problems:
        for spec in args.optimizers:
            if not available(spec):
                print(f"note: {spec} is not installed; skipped", flush=True)
                continue
            path = cache_file(args.cache, problem, spec, args.iterations)
            path.parent.mkdir(parents=True, exist_ok=True)
            done = load_cache(path)
            k, n = args.shard
            todo = [s for s in seed_range(args) if s not in done and s % n == k]
            if not todo:
                continue
            t0 = time.time()
            with open(path, "a") as fh:
                for s in todo:
                    fh.write(json.dumps(run_one(problem, spec, s, args.iterations)) + "\n")
                    fh.flush()
            print(f"{problem:<16} {spec:<28} {len(todo)} seeds in {time.time() - t0:.0f}s", flush=True)


def seed_range(args) -> range:
    return range(args.first_seed, args.first_seed + args.seeds)


def wilcoxon(a: np.ndarray, b: np.ndarray) -> float:
    from scipy.stats import wilcoxon as w
    d = a - b
    if np.allclose(d, 0):
        return 1.0
    return float(w(a, b, zero_method="zsplit").pvalue)


def report(args) -> int:
    rows, curves = [], {}
    ours = args.optimizers[0]
    missed = []
    for problem in args.problems:
        res = {}
        for spec in args.optimizers:
            done = load_cache(cache_file(args.cache, problem, spec, args.iterations))
            seeds = [s for s in seed_range(args) if s in done]
            if len(seeds) >= min(10, args.seeds):      # a peer still running is shown with its seeds so far
                res[spec] = {s: done[s] for s in seeds}
        if ours not in res or len(res[ours]) < args.seeds:
            continue
        curves[problem] = {spec: np.nanmean([r["grid"] for r in rs.values()], axis=0) for spec, rs in res.items()}
        final = {spec: np.array([r["final"] for r in rs.values()]) for spec, rs in res.items()}
        print(f"\n{problem}  ({args.seeds} seeds unless noted; regret of the incumbent; p = paired Wilcoxon vs "
              f"{ours} on the common seeds)")
        print(f"  {'optimizer':<30} {'mean':>9} {'s.e.':>8} {'median':>9} {'evals':>6} {'cpu/run':>8} "
              f"{'ours/it':>8} {'p':>8} {'seeds':>6}")

        def paired(spec):
            common = sorted(set(res[ours]) & set(res[spec]))
            return (np.array([res[ours][s]["final"] for s in common]),
                    np.array([res[spec][s]["final"] for s in common]))

        for spec, r in final.items():
            a, b = paired(spec)
            p = "" if spec == ours else f"{wilcoxon(a, b):8.3g}"
            ratio = a.mean() / b.mean() if b.mean() > 0 else math.inf
            ev = np.mean([x["evaluations"] for x in res[spec].values()])
            cpu = np.mean([x["cpu"] for x in res[spec].values()])
            print(f"  {spec:<30} {r.mean():9.4f} {r.std(ddof=1) / math.sqrt(r.size):8.4f} "
                  f"{np.median(r):9.4f} {ev:6.0f} {cpu:7.2f}s {ratio:8.3f} {p:>8} {r.size:6d}")
        checks = []
        for peer, factor in (("hyperband", 1.0), ("random", 0.8), ("hpbandster", 1.0)):
            if peer in final:
                a, b = paired(peer)
                ok = a.mean() <= factor * b.mean()
                note = "" if b.size == args.seeds else f" ({b.size} common seeds)"
                checks.append(f"mean <= {factor:g} x {peer}: {'yes' if ok else 'NO'}{note}")
                if not ok:
                    missed.append(f"{problem}: {ours} mean {a.mean():.4f} > {factor:g} x {peer} "
                                  f"{b.mean():.4f}{note}")
        if "hyperband" in final:
            a, b = paired("hyperband")
            worse = a.mean() > b.mean() and wilcoxon(a, b) < 0.05
            checks.append(f"significantly worse than hyperband: {'YES' if worse else 'no'}")
            if worse:
                missed.append(f"{problem}: significantly worse than hyperband")
        print("  targets: " + "; ".join(checks))
        rows.append(problem)
    print("\nmissed targets:" if missed else "\nall targets met", *missed, sep="\n  ")
    if args.markdown:
        markdown(args, ours)
    if args.png and curves:
        plot(curves, args.png, args.seeds)
    return 0


def markdown(args, ours: str) -> None:
    """The results table (docs/results/optimizers.md): mean regret (s.e.) per problem and optimizer, ratios and p of ours."""
    specs = args.optimizers
    head = ["problem", *specs, f"{ours}/hyperband", f"{ours}/random", f"{ours}/hpbandster", "p vs hyperband"]
    print("\n| " + " | ".join(head) + " |")
    print("| --- | " + " | ".join("---:" for _ in head[1:]) + " |")
    for problem in args.problems:
        final, n, seeds_of, by_seed = {}, {}, {}, {}
        for spec in specs:
            done = load_cache(cache_file(args.cache, problem, spec, args.iterations))
            seeds = [s for s in seed_range(args) if s in done]
            if len(seeds) >= min(10, args.seeds):
                final[spec] = np.array([done[s]["final"] for s in seeds])
                n[spec] = len(seeds)
                seeds_of[spec] = set(seeds)
                by_seed[spec] = {s: done[s]["final"] for s in seeds}
        if ours not in final or n[ours] < args.seeds:
            continue
        cells = []
        for spec in specs:
            if spec not in final:
                cells.append("–")
                continue
            r = final[spec]
            note = "" if n[spec] == args.seeds else f" [{n[spec]} seeds]"
            # three significant digits: the tables' regrets are a few milliseconds
            cells.append(f"{r.mean():.3g} ({r.std(ddof=1) / math.sqrt(r.size):.2g}){note}")
        a = final[ours]

        def ratio(peer):
            if peer not in final:
                return "–"
            common = [s for s in seed_range(args) if s in seeds_of[ours] and s in seeds_of[peer]]
            x = np.mean([by_seed[ours][s] for s in common])
            y = np.mean([by_seed[peer][s] for s in common])
            return f"{x / y:.2f}"

        p = f"{wilcoxon(a, final['hyperband']):.2g}" if "hyperband" in final and n["hyperband"] == a.size else "–"
        print(f"| {problem} | " + " | ".join(cells) + f" | {ratio('hyperband')} | {ratio('random')} | "
              f"{ratio('hpbandster')} | {p} |")


def plot(curves: dict, png: Path, seeds: int) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = len(curves)
    cols = 5
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.7 * rows), squeeze=False)
    for ax, (problem, by_spec) in zip(axes.flat, curves.items()):
        for spec, curve in by_spec.items():
            ax.plot(GRID, curve, label=spec, lw=1.6 if spec == "bohb" else 1.0)
        ax.set_yscale("log")
        ax.set_title(problem, fontsize=9)
        ax.set_xlabel("fraction of the budget", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].set_ylabel(f"mean regret ({seeds} seeds)", fontsize=8)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", nargs="*", default=PROBLEMS)
    ap.add_argument("--optimizers", nargs="*", default=DEFAULT_OPTIMIZERS,
                    help="the first one is compared with the others")
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--first-seed", type=int, default=0,
                    help="seeds first..first+seeds-1 (e.g. 100: development seeds apart from the reported 0-49)")
    ap.add_argument("--iterations", type=int, default=12)
    ap.add_argument("--cache", type=Path, default=ROOT / "benchmarks" / ".cache" / "suite")
    ap.add_argument("--report", action="store_true", help="only print the table from the cache")
    ap.add_argument("--shard", type=lambda t: tuple(map(int, t.split("/"))), default=(0, 1),
                    help="K/N: compute only the seeds s with s %% N == K (to run N processes)")
    ap.add_argument("--png", type=Path, default=None)
    ap.add_argument("--markdown", action="store_true", help="also print the results table (docs/results/optimizers.md)")
    args = ap.parse_args(argv)
    if not args.report:
        compute(args)
    return report(args)


def with_fixed_hash_seed() -> None:
    """Re-run this script with ``PYTHONHASHSEED=0`` unless it has that already.

    SMAC3 2.4.1's choices depend on the iteration order of a set of strings: the same seed gave a regret of
    0.003 under hash seed 0 and 0.389 under hash seed 1 (cond8, seed 1). A cached result must be what the
    next run would compute."""
    if os.environ.get("PYTHONHASHSEED") != "0":
        os.environ["PYTHONHASHSEED"] = "0"
        os.execv(sys.executable, [sys.executable, *sys.argv])


if __name__ == "__main__":
    with_fixed_hash_seed()
    raise SystemExit(main())
