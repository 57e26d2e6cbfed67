"""Peer optimizers on the suite's problems (the ``bench`` extra; never imported by hyperplan).

* ``hpbandster``: HpBandSter 0.7.4's BOHB config generator
  (``hpbandster.optimizers.config_generators.bohb.BOHB``, its defaults),
  driven ask/tell-style: HyperPlan's Hyperband supplies the schedule (the
  same brackets, budgets and promotions as HpBandSter's own master, run
  with one worker) and every new configuration comes from
  ``get_config(budget)``; every result goes to ``new_result``. No name
  server or Pyro4 is involved: the model and the sampling are HpBandSter's
  code, only the bookkeeping around them is ours. Its global NumPy RNG
  and the ConfigSpace are seeded per run. One speed patch: SciPy's
  ``truncnorm.rvs``, two thirds of its run time, is replaced in its module
  by an inverse-CDF draw of the same truncated normal from the same global
  NumPy RNG (same distribution, another random stream).
* ``optuna``: Optuna's ``TPESampler(seed)`` with a ``HyperbandPruner``
  (min 1 x, max 27 x, reduction factor 3 in budget steps). A trial is
  evaluated at each rung budget in turn until it is pruned or reaches the
  largest one; each evaluation costs its budget. Trials run until the next
  evaluation would exceed the total budget.
* ``smac``: SMAC3's ``MultiFidelityFacade`` (random forest, Hyperband
  intensifier, eta 3), ask/tell, with the same total-budget rule. A failed
  evaluation is told as CRASHED with the worst successful loss so far as its
  cost (:func:`_failure_cost`); SMBO's per-tell save to disk is switched off
  for the run (I/O only).
"""

from __future__ import annotations

import importlib.util
import logging
import warnings

import numpy as np

from hyperplan.optimizers import Hyperband

from .drivers import drive
from hyperplan.optimizers.space import Bool, Categorical, Float, Int

_MODULES = {"hpbandster": "hpbandster", "optuna": "optuna", "smac": "smac"}


def available(name: str) -> bool:
    return name in _MODULES and importlib.util.find_spec(_MODULES[name]) is not None


# ----------------------------------------------------------------------------- ConfigSpace
def config_space(space, seed: int):
    import ConfigSpace as CS
    cs = CS.ConfigurationSpace(seed=seed)
    hps = {}
    for p in space.parameters:
        if isinstance(p, Bool):
            hp = CS.CategoricalHyperparameter(p.name, [False, True], default_value=p.default)
        elif isinstance(p, Categorical):
            hp = CS.CategoricalHyperparameter(p.name, list(p.choices), default_value=p.default)
        elif isinstance(p, Int):
            hp = CS.UniformIntegerHyperparameter(p.name, p.low, p.high, log=p.log, default_value=p.default)
        elif isinstance(p, Float):
            hp = CS.UniformFloatHyperparameter(p.name, p.low, p.high, log=p.log, default_value=p.default)
        else:
            raise TypeError(p)
        hps[p.name] = hp
    cs.add(list(hps.values()))
    for p in space.parameters:
        conds = [CS.InCondition(hps[p.name], hps[parent], list(values))
                 for parent, values in (p.active_when or {}).items()]
        if len(conds) == 1:
            cs.add(conds[0])
        elif conds:
            cs.add(CS.AndConjunction(*conds))
    return cs


def to_ours(space, values: dict) -> dict:
    out = {}
    for p in space.parameters:
        if p.name not in values or values[p.name] is None:
            continue
        v = values[p.name]
        if isinstance(p, Bool):
            v = bool(v) if not isinstance(v, str) else v == "True"
        elif isinstance(p, Categorical):
            v = str(v)
        elif isinstance(p, Int):
            v = int(v)
        else:
            v = float(v)
        out[p.name] = v
    return space.validate(out)


# ----------------------------------------------------------------------------- HpBandSter
class _Job:
    """The attributes of an HpBandSter job that its config generator reads."""

    def __init__(self, config, budget, loss):
        self.kwargs = {"budget": budget, "config": config}
        self.result = None if loss is None else {"loss": loss}
        self.exception = None
        self.timestamps = {}
        self.id = (0, 0, 0)


class _HpBandSterHyperband(Hyperband):
    def __init__(self, space, cg, **kw):
        super().__init__(space, confirm=1, **kw)      # HpBandSter: the best single loss
        self.cg = cg
        self.raw: dict[str, dict] = {}

    def _sample(self, budget):
        raw, info = self.cg.get_config(budget)
        config = to_ours(self.space, raw)
        self._pending_raw = raw
        return config, bool(info.get("model_based_pick"))

    def _next_job(self):
        job = super()._next_job()
        if job is not None:
            it = self._iterations[job.iteration]
            key = (job.iteration, job.config_index)
            if job.rung == 0 and key not in self.raw:
                self.raw[key] = self._pending_raw
            del it
        return job

    def _on_result(self, result):
        super()._on_result(result)
        raw = self.raw[(result.job.iteration, result.job.config_index)]
        loss = result.loss if result.status.value == "SUCCESS" else None
        self.cg.new_result(_Job(raw, result.job.budget, loss))


class _FastTruncnorm:
    """``scipy.stats.truncnorm.rvs(a, b, loc, scale)`` by the inverse CDF, from NumPy's global RNG."""

    @staticmethod
    def rvs(a, b, loc=0.0, scale=1.0):
        from scipy.special import ndtr, ndtri
        lo, hi = ndtr(a), ndtr(b)
        return float(loc + scale * ndtri(lo + np.random.random() * (hi - lo)))


class _Sps:
    truncnorm = _FastTruncnorm


def run_hpbandster(problem, seed, settings):
    from hpbandster.optimizers.config_generators import bohb as hpb_bohb
    from hpbandster.optimizers.config_generators.bohb import BOHB as CG
    hpb_bohb.sps = _Sps
    logging.getLogger("hpbandster").setLevel(logging.ERROR)
    np.random.seed(seed)                       # HpBandSter samples with NumPy's global RNG
    cs = config_space(problem.space, seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cg = CG(cs)
        opt = _HpBandSterHyperband(problem.space, cg, seed=seed, n_iterations=settings["iterations"],
                                   **{k: settings[k] for k in ("min_budget", "max_budget", "eta")})
        return drive(opt, problem, seed)


# ----------------------------------------------------------------------------- Optuna
def _suggest(trial, space) -> dict:
    values: dict = {}
    for name in _topological(space):
        p = space[name]
        cond = p.active_when or {}
        if any(parent not in values or values[parent] not in vals for parent, vals in cond.items()):
            continue
        if isinstance(p, Bool):
            values[name] = trial.suggest_categorical(name, [False, True])
        elif isinstance(p, Categorical):
            values[name] = trial.suggest_categorical(name, list(p.choices))
        elif isinstance(p, Int):
            values[name] = trial.suggest_int(name, p.low, p.high, log=p.log)
        else:
            values[name] = trial.suggest_float(name, p.low, p.high, log=p.log)
    return space.validate(values)


def _topological(space) -> list[str]:
    order: list[str] = []
    names = list(space.names)
    while len(order) < len(names):
        for n in names:
            if n not in order and all(parent in order for parent in (space[n].active_when or {})):
                order.append(n)
    return order


def _rungs(settings) -> list[float]:
    b, out = settings["max_budget"], []
    while b >= settings["min_budget"] * (1 - 1e-9):
        out.append(b)
        b /= settings["eta"]
    return out[::-1]


def _total(problem, settings) -> float:
    from optsuite.drivers import schedule_cost
    return schedule_cost(space=problem.space, **settings) * getattr(problem, "n_problems", 1)


def run_optuna(problem, seed, settings):
    import optuna
    optuna.logging.set_verbosity(optuna.logging.ERROR)
    rungs = _rungs(settings)
    pruner = optuna.pruners.HyperbandPruner(min_resource=1, max_resource=round(rungs[-1] / rungs[0]),
                                            reduction_factor=settings["eta"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # a fixed name: the pruner assigns trials to brackets by a hash of the study name (random otherwise)
        study = optuna.create_study(sampler=optuna.samplers.TPESampler(seed=seed), pruner=pruner,
                                    study_name=f"suite-{seed}")
        total, used, out = _total(problem, settings), 0.0, []
        rng = np.random.default_rng([seed, 99])
        unit = getattr(problem, "n_problems", 1)
        while True:
            trial = study.ask()
            config = _suggest(trial, problem.space)
            state, value = optuna.trial.TrialState.COMPLETE, None
            for b in rungs:
                if used + b * unit > total + 1e-9:
                    study.tell(trial, state=optuna.trial.TrialState.FAIL)
                    return out
                status, loss, cost = problem.evaluate(config, b, rng)
                used += cost
                out.append((config, b, status, loss, cost))
                if status != "SUCCESS":
                    state = optuna.trial.TrialState.FAIL
                    break
                value = loss
                trial.report(loss, step=round(b / rungs[0]))
                if trial.should_prune():
                    state = optuna.trial.TrialState.PRUNED
                    break
            study.tell(trial, value if state == optuna.trial.TrialState.COMPLETE else None, state=state)


# ----------------------------------------------------------------------------- SMAC3
def run_smac(problem, seed, settings):
    import tempfile
    from pathlib import Path

    from smac import MultiFidelityFacade, Scenario
    from smac.intensifier.hyperband import Hyperband as SmacHB
    from smac.runhistory.dataclasses import TrialValue
    from smac.runner.abstract_runner import StatusType
    logging.getLogger("smac").setLevel(logging.ERROR)
    cs = config_space(problem.space, seed)
    total = _total(problem, settings)
    unit = getattr(problem, "n_problems", 1)
    with warnings.catch_warnings(), tempfile.TemporaryDirectory(prefix=f"smac-{seed}-") as tmp:
        warnings.simplefilter("ignore")
        scenario = Scenario(cs, deterministic=True, n_trials=100_000, min_budget=settings["min_budget"],
                            max_budget=settings["max_budget"], seed=seed, output_directory=Path(tmp))
        smac = MultiFidelityFacade(scenario, target_function=lambda config, seed, budget: 0.0,
                                   intensifier=SmacHB(scenario, eta=settings["eta"], incumbent_selection="highest_budget"),
                                   overwrite=True, logging_level=40)
        # SMBO writes its whole run history to disk after every tell (a quarter of its run time); nothing
        # reads it back in a run that never resumes
        smac._optimizer.save = lambda: None
        rng = np.random.default_rng([seed, 99])
        used, out, worst = 0.0, [], None
        while True:
            info = smac.ask()
            b = float(info.budget)
            if used + b * unit > total + 1e-9:
                return out
            config = to_ours(problem.space, dict(info.config))
            status, loss, cost = problem.evaluate(config, b, rng)
            used += cost
            out.append((config, b, status, loss, cost))
            if status == "SUCCESS":
                worst = loss if worst is None else max(worst, loss)
                smac.tell(info, TrialValue(cost=loss))
            else:
                smac.tell(info, TrialValue(cost=_failure_cost(worst), status=StatusType.CRASHED))


def _failure_cost(worst: float | None) -> float:
    """A failure's cost for SMAC's random forest: the worst successful loss so far (1.0 before any).

    SMAC's own crash cost, +inf, reaches the forest's training targets through its log-scaled encoder
    as NaN and -inf; HpBandSter's and our KDE split good from bad by rank, where +inf is harmless."""
    return 1.0 if worst is None else float(worst)


RUNNERS = {"hpbandster": run_hpbandster, "optuna": run_optuna, "smac": run_smac}
