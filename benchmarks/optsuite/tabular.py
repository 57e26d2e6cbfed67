"""The tabular benchmark: optimizer queries answered from recorded real planning.

The data (``benchmarks/data/tabular_speed.json.gz``, made by
``benchmarks/record_tabular.py``) holds, per table of three problems, the
speed-mode run records of every sampled configuration of
``configs/spaces/speed.yaml`` planned once at the largest budget ``B``.

A query (configuration x, budget b <= B) is answered in two steps:

1. **Nearest recorded configuration**: among the recorded configurations
   with x's planner, the one nearest to x in the unit encoding (Euclidean
   over the active dimensions; a category mismatch counts 1).
2. **Resample**: per problem, a speed-mode session of b seconds is
   simulated by drawing that configuration's recorded runs with
   replacement (an unsolved run, censored at its time, is redrawn among
   the longer runs where more time is left: :func:`resample`): a drawn
   solved run whose time fits in the time left is a solved run, otherwise
   it is the cut-off (unsolved) run and the session ends. The L_q loss
   (q = 0.7, HyperPlan's :mod:`hyperplan.study.losses`) of the simulated records
   is the answer. A cut-off run recorded as unsolved keeps
   its goal distance; a derived cut-off of a run that solved later has no
   distance of its own: it ends as that configuration's recorded cut-off
   run ended (its status and goal distance: a planner that reports
   approximate paths keeps doing so, one that times out without a path
   too), or, when every recorded run solved, as a timeout at distance
   ``d_cut`` (the median goal distance of the unsolved runs of the directly
   planned check jobs). ``check()`` compares derived with directly planned
   losses.

Regret uses the noise-free loss: the mean L_q at B of ``EXPECTED_DRAWS``
resampled sessions (the expectation of what an evaluation answers, by
Monte Carlo with a fixed seed, cached in ``benchmarks/.cache/tabular``),
minus the best such value in the table. The recorded order alone
(:meth:`Tabular.loss_at`) is one draw: a configuration whose three recorded
sessions happened to open with a solved run scores low there even when one
of its runs in three ran 1.3 s without a solution (a LazyPRM on Baxter Box:
0.05 s in recorded order, 11.9 s expected), and a regret measured on it
rewarded optimizers for landing on such configurations by luck. An
evaluation costs ``b x problems`` planner-seconds (speed mode uses the
whole budget).
"""

from __future__ import annotations

import gzip
import hashlib
import json
import os
import zlib
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from hyperplan.study.losses import get_loss
from hyperplan.planning.records import EXACT, TIMEOUT, RunRecord
from hyperplan.optimizers.space import SearchSpace

DATA = Path(__file__).resolve().parents[1] / "data" / "tabular_speed.json.gz"
CACHE = Path(__file__).resolve().parents[1] / ".cache" / "tabular"
#: resampled sessions per configuration behind the noise-free loss (its Monte Carlo error on the best
#: configurations is below 1 ms; on those that fail a problem now and then it is a few seconds)
EXPECTED_DRAWS = 400


#: the version of the query answer (:func:`resample`): results cached under another were computed
#: with other noise or regret ("km-mean": censored runs redrawn, regret on the expected loss, since
#: 2026-12-15; before, no suffix)
NOISE = "km-mean"


def data_digest(path: str = str(DATA)) -> str:
    """A short digest of a recorded table and of the noise model, for caches of results computed on it."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:10] + f"-{NOISE}"


@lru_cache(maxsize=None)
def load(path: str = str(DATA)) -> dict:
    with gzip.open(path, "rt") as fh:
        return json.load(fh)


def _records(problem: str, runs, d_cut: float, cut=None) -> list[RunRecord]:
    """RunRecords of compact runs; a derived cut-off ends like ``cut`` (status, d), else timeout at d_cut."""
    out = []
    for j, (status, t, d) in enumerate(runs):
        if status == "derived-cut":
            status, d = cut if cut is not None else (TIMEOUT, d_cut)
        out.append(RunRecord(problem, j, status, float(t), None, None, None, d, (), 0))
    return out


def _session(runs, budget: float, cut_time) -> list:
    """Runs taken in order until ``budget`` seconds are used; the run that does not fit (or fails)
    ends the session, charged ``cut_time(t, left)`` seconds."""
    out, used = [], 0.0
    for status, t, d in runs:
        left = budget - used
        if left <= 1e-3:
            break
        if status == EXACT and t <= left:
            out.append([status, t, d])
            used += t
            continue
        out.append([status if status != EXACT else "derived-cut", cut_time(t, left), d])
        break
    return out


def derive(runs: list, budget: float) -> list:
    """The recorded runs (in order) as a speed-mode session of ``budget`` seconds."""
    return _session(runs, budget, min)


def resample(runs: list, budget: float, rng: np.random.Generator, max_runs: int = 1000) -> list:
    """A speed-mode session of ``budget`` seconds drawn from ``runs`` with replacement.

    An unsolved recorded run is censored: it ran ``t`` seconds without a
    solution, and says nothing about what it would have done with more time.
    Most are the cut-off run of their session, given only the seconds the
    session had left (0.08 s after 27 solved runs of the best Fetch Shelf
    configuration). Drawn where more than its ``t`` is left, it is redrawn
    among the runs recorded longer than ``t`` (solved or not), and stays a
    failure only when there is none: a draw from the Kaplan-Meier estimate of
    the run-time distribution (Efron's redistribution to the right). Taken
    as a failure instead, a censored run drawn first made a planner that
    solves in 0.03 s fail the problem of a 1.5 s session (loss t + l_max):
    the best Fetch Shelf configuration did so in 9.5 % of its sessions,
    while a planner whose one run per session returns an approximate path
    never varies.
    """
    times = np.array([t for _, t, _ in runs], dtype=float)
    idx = rng.integers(len(runs), size=max_runs)

    def drawn():
        used = 0.0
        for k in idx:
            status, t, _ = runs[k]
            while status != EXACT and t < budget - used:
                longer = np.flatnonzero(times > t)
                if longer.size == 0:
                    break
                k = int(longer[rng.integers(longer.size)])
                status, t, _ = runs[k]
            if status == EXACT:
                used += t
            yield runs[k]

    return _session(drawn(), budget, lambda t, left: left)


class Tabular:
    """One table as an optimizer benchmark problem (see the module docstring)."""

    def __init__(self, table: str, path: str = str(DATA), d_cut: float | None = None,
                 shuffle_seed: int | None = None):
        data = load(path)
        self.name = f"tab-{table}"
        self.table = table
        self.space = SearchSpace.from_dict(data["space"])
        self.max_budget = float(data["max_budget"])
        self.eta = int(data["eta"])
        self.min_budget = self.max_budget / self.eta ** 2
        self.loss = get_loss("L_q", q=data["loss"]["q"], l_max=data["loss"]["l_max"])
        self.configs = data["configs"]
        self.runs = data["records"][table]              # per config: {problem: [[status, t, d], ...]}
        if shuffle_seed is not None:
            # an unrelated table: the same configurations with their records shuffled
            perm = np.random.default_rng(shuffle_seed).permutation(len(self.runs))
            self.runs = [self.runs[i] for i in perm]
        self.n_problems = len(self.runs[0])
        self.d_cut = d_cut if d_cut is not None else default_d_cut(data)
        self._vectors = np.array([self.space.encode(c) for c in self.configs])
        self._planner = np.array([c["planner"] for c in self.configs])
        self.card = self.space.cardinalities
        # how each configuration's recorded session ended when it did not solve: its derived
        # cut-offs end the same way (a planner that reports approximate paths keeps doing so)
        self._cuts = [{p: next(((s, d) for s, _, d in r[::-1] if s != EXACT), None) for p, r in runs.items()}
                      for runs in self.runs]
        self._digest = data_digest(path)
        self._shuffle_seed = shuffle_seed

    @cached_property
    def true(self) -> np.ndarray:
        """Per recorded configuration, its expected loss at the largest budget (computed when first asked:
        a table that is only a warm start's source never needs it)."""
        return self.expected_losses(self.max_budget)

    @property
    def optimum(self) -> float:
        return float(self.true.min())

    def _loss_of(self, runs_by_problem: dict, budget: float, index: int | None = None) -> float:
        cuts = self._cuts[index] if index is not None else {}
        recs = {p: _records(p, r, self.d_cut, cuts.get(p)) for p, r in runs_by_problem.items()}
        return self.loss.evaluate(recs, budget)[0]

    def nearest(self, config: dict) -> int:
        v = self.space.encode(config)
        same = np.flatnonzero(self._planner == config["planner"])
        cand = self._vectors[same]
        known = np.isfinite(v)
        diff = cand[:, known] - v[known]
        cat = self.card[known] > 0
        diff[:, cat] = (np.abs(diff[:, cat]) > 0.5).astype(float)
        diff = np.nan_to_num(diff, nan=1.0)
        return int(same[np.argmin(np.sum(diff * diff, axis=1))])

    def loss_at(self, index: int, budget: float) -> float:
        """The recorded-order loss of recorded configuration ``index`` at ``budget``: one draw of its noise
        (the noise-free loss is :meth:`expected_losses`)."""
        return self._loss_of({p: derive(r, budget) for p, r in self.runs[index].items()}, budget, index)

    def expected_losses(self, budget: float, draws: int = EXPECTED_DRAWS) -> np.ndarray:
        """Per recorded configuration, the mean loss of ``draws`` resampled sessions of ``budget`` seconds."""
        key = f"expected-{self.table}-{budget:.6g}-{draws}-shuffle{self._shuffle_seed}@{self._digest}.npy"
        path = CACHE / key
        if path.exists():
            return np.load(path)
        rng = np.random.default_rng([zlib.crc32(self.table.encode()), round(budget * 1e6), draws])
        out = np.array([np.mean([self._loss_of({p: resample(r, budget, rng) for p, r in runs.items()}, budget, i)
                                 for _ in range(draws)]) for i, runs in enumerate(self.runs)])
        CACHE.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with open(tmp, "wb") as fh:
            np.save(fh, out)
        os.replace(tmp, path)           # shards of the suite may compute it at the same time
        return out

    def true_loss(self, config: dict) -> float:
        return float(self.true[self.nearest(config)])

    def evaluate(self, config: dict, budget: float, rng: np.random.Generator):
        i = self.nearest(config)
        sessions = {p: resample(r, budget, rng) for p, r in self.runs[i].items()}
        return "SUCCESS", self._loss_of(sessions, budget, i), budget * self.n_problems


def default_d_cut(data: dict) -> float:
    """Median goal distance of the unsolved runs of the directly planned check jobs (1.0 if none)."""
    ds = [d for job in data.get("direct", []) for runs in job["runs"].values()
          for status, _, d in runs if status != EXACT and d is not None]
    return float(np.median(ds)) if ds else 1.0


def check(path: str = str(DATA)) -> list[tuple[int, float, float, float]]:
    """(config index, budget, derived loss, directly planned loss) for every check job."""
    data = load(path)
    table = next(iter(data["records"]))
    tab = Tabular(table, path)
    out = []
    for job in data["direct"]:
        direct = tab._loss_of(job["runs"], job["budget"])
        out.append((job["index"], job["budget"], tab.loss_at(job["index"], job["budget"]), direct))
    return out
