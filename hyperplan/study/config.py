"""The run config of ``hyperplan optimize``: load, validate, defaults, and ``run.yaml``.

::

    problems: [../scenes/problems/fetch_box.yaml, "../scenes/generated/fetch/box/*.yaml"]
    robot: ../robots/fetch.yaml        # optional: every problem must use this robot
    loss: {name: L_q, q: 0.7, l_max: 100}        # or just: L_q | D_q | C_q
    budgets: {min: 0.5, max: 4.5, eta: 3}        # or {max: 729, iterations: 7, eta: 3}: HpBandSter's
                                                 # n_iterations, min = max / eta^iterations (2021 code)
    optimizer: {name: bohb, seed: 0, brackets: 6}  # bohb | hyperband | random; BOHB settings too
                                       # warm_start: [../runs/box]  earlier runs seed BOHB's model
                                       # warm_start_first: 3  their best tried first (0: model only)
    space: spaces/speed.yaml           # a file (relative to this one or to configs/) or inline mapping
    engine: auto                       # auto | python | native
    workers: 2                         # default: one per core
    output: ../runs/quickstart         # where the SQLite store and reports go
    test_budget: 120                   # optional: evaluate's t per problem (default: the max budget)
    representation: mesh               # mesh | octomap
    collision: mesh                    # the robot: mesh (exact) | spheres (native engine) | vamp (VAMP's
                                       # robots; solutions re-validated on meshes by default: docs/vamp.md)
    vamp: {padding: 0.005, self_check: true, lazy: true}  # collision: vamp only (the defaults): obstacles
                                       # grown by padding (m); self-collisions checked again (true: every
                                       # pair, false, or [link, ...]: their pairs); lazy: on the solution
                                       # path first, on every state only if it fails: docs/vamp.md
    memory_limit_mb: 4096              # per worker; past it an evaluation is MEMOUT
    executor: {kind: local}            # or {kind: dask, scheduler: tcp://host:8786}
    validate_paths: true               # re-validate every solution (default false), or
                                       # {factor: 10}: that many times finer than the motion validator
    deterministic: true                # losses from validity checks, not wall time (native engine), or
                                       # {checks_per_second: 150000}: the rate that converts them

With ``validate_paths`` every exact solution is re-checked by the other
engine's collision checker at a finer resolution (:mod:`hyperplan.planning.validation`);
one found invalid becomes status ``invalid_path`` and counts as unsolved.

Paths are relative to the config file. Every field is checked; unknown keys
are errors that list the known ones. ``run.yaml`` in a run's output directory
(:func:`write_run_config`) is the same config made self-contained: absolute
paths, the space inline; evaluate, report and portfolio read it back with
:func:`load_run`.
"""

from __future__ import annotations

import glob
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ..constants import VALIDATION_FACTOR, VAMP_VALIDATION_FACTOR
from ..engines import ENGINES
from ..engines.vamp import VampOptions
from ..errors import UserError
from ..executors.dask_address import parse_scheduler
from ..fsio import atomic_write_text
from ..optimizers.base import DEFAULT_CONFIRM
from ..optimizers.hyperband import from_iterations_budgets, schedule_size
from ..optimizers.space import SearchSpace
from ..optimizers.warm_start import WARM_FIRST
from ..planning.job import COLLISION_MODELS, DEFAULT_OCTOMAP_RESOLUTION, DEFAULT_SEGMENT_FRACTION, REPRESENTATIONS
from ..planning.names import check_planner_names
from ..yamlio import Fields, load_yaml, short_repr
from .losses import Loss, get_loss

TOP_FIELDS = {"problems", "robot", "loss", "budgets", "optimizer", "space", "engine", "workers",
              "output", "representation", "collision", "memory_limit_mb", "octomap_resolution", "max_runs",
              "simplify_time", "segment_fraction", "executor", "validate_paths", "test_budget", "deterministic",
              "vamp"}
EXECUTORS = ("local", "dask")
OPTIMIZERS = ("bohb", "hyperband", "random")
BOHB_FIELDS = {"min_points_in_model", "top_n_percent", "num_samples", "random_fraction",
               "bandwidth_factor", "min_bandwidth", "category_floor", "ratio_dims", "pool_budgets",
               "prior_weight", "warm_trust_early"}
#: optimizer: {...} fields besides the BOHB settings
OPTIMIZER_FIELDS = {"name", "seed", "brackets", "n_configs", "warm_start", "warm_start_first", "confirm"}
LOSS_FIELDS = {"name", "q", "l_max", "m"}
BUDGET_FIELDS = {"min", "max", "eta", "iterations"}
EXECUTOR_FIELDS = {"kind", "scheduler"}
CONFIGS_DIR = Path(__file__).resolve().parents[2] / "configs"

RUN_CONFIG = "run.yaml"

#: the smallest budget (s): below it a plan measures the clock, not the planner
MIN_BUDGET = 0.001
#: the largest budget (s), a day per problem: beyond it a typo, not a plan
MAX_BUDGET = 86_400.0
#: the most evaluations one run may plan (its schedule is held in memory)
MAX_EVALUATIONS = 100_000
#: --deterministic: validity checks per second a run's checks are counted at (docs/deterministic.md)
DEFAULT_CHECK_RATE = 150_000.0

#: the parts of a config that must not change when a run is resumed
FINGERPRINT_KEYS = ["problems", "loss", "budgets", "optimizer", "space", "engine", "representation",
                    "max_runs", "simplify_time", "segment_fraction", "octomap_resolution", "validate_paths",
                    "deterministic", "vamp"]


@dataclass(frozen=True)
class RunConfig:
    """A validated run config; change it with ``load_config(path, overrides=...)``."""

    file: str
    problems: list[str]
    loss: Loss
    min_budget: float
    max_budget: float
    eta: int
    optimizer: str
    seed: int
    brackets: int | None
    n_configs: int | None
    bohb: dict[str, Any]
    space: SearchSpace
    engine: str
    workers: int
    output: Path
    representation: str
    memory_limit_mb: int | None
    octomap_resolution: float
    max_runs: int
    simplify_time: float
    segment_fraction: float
    robot: str | None = None
    collision: str = "mesh"
    warm_start: list[str] = field(default_factory=list)
    #: the best configurations of each earlier run tried first (0: they only feed the model)
    warm_start_first: int = WARM_FIRST
    confirm: int = DEFAULT_CONFIRM
    test_budget: float | None = None
    executor: str = "local"
    scheduler: str | None = None
    #: re-validation factor (times finer than the motion validator), None when off
    validate_paths: float | None = None
    space_file: str | None = None  # where the space came from (None: inline in the config)
    #: --deterministic: validity checks per second that a run's time is counted in (None: wall time)
    check_rate: float | None = None
    #: collision: vamp's padding and self-collision check
    vamp: VampOptions = VampOptions()

    def fingerprint_dict(self) -> dict[str, Any]:
        """A JSON-ready summary of what the run is (stored; compared on resume)."""
        return {
            "problems": [os.path.relpath(p, Path(self.file).parent) for p in self.problems],
            "loss": {"name": self.loss.name, **self.loss.params()},
            "budgets": {"min": self.min_budget, "max": self.max_budget, "eta": self.eta},
            "optimizer": {"name": self.optimizer, "seed": self.seed, "brackets": self.brackets,
                          "n_configs": self.n_configs, **self.bohb,
                          # left out at 1 (the rule before confirmation existed): older runs resume with confirm: 1
                          **({"confirm": self.confirm} if self.confirm != 1 else {}),
                          # only when set, so runs made before warm starts existed keep their fingerprint
                          **({"warm_start": [os.path.relpath(d, Path(self.file).parent) for d in self.warm_start]}
                             if self.warm_start else {}),
                          **({"warm_start_first": self.warm_start_first}
                             if self.warm_start and self.warm_start_first != WARM_FIRST else {})},
            "space": self.space.to_dict(),
            "engine": self.engine,
            "representation": self.representation,
            # only when not the default, so stores made before this field resume
            **({"collision": self.collision} if self.collision != "mesh" else {}),
            "max_runs": self.max_runs,
            "simplify_time": self.simplify_time,
            "segment_fraction": self.segment_fraction,
            "octomap_resolution": self.octomap_resolution,
            "workers": self.workers,
            # only when on, so that stores made before this option resume unchanged
            **({"validate_paths": self.validate_paths} if self.validate_paths else {}),
            **({"deterministic": {"checks_per_second": self.check_rate}} if self.check_rate else {}),
            **({"vamp": _vamp_dict(self.vamp)} if self.collision == "vamp" else {}),
        }


def _resolve_problems(value, f: Fields, base: Path) -> list[str]:
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list) or not items or not all(isinstance(v, str) for v in items):
        raise f.error("problems", "expected a path, a glob, or a list of them")
    out: list[str] = []
    for item in items:
        pattern = str(base / item)
        matches = sorted(glob.glob(pattern)) if any(ch in item for ch in "*?[") else [pattern]
        if not matches:
            raise f.error("problems", f"{item!r} matches no file")
        for m in matches:
            if not Path(m).is_file():
                raise f.error("problems", f"{item!r}: file {m} not found")
            if m not in out:
                out.append(m)
    return out


def _space(value, f: Fields, base: Path) -> tuple[SearchSpace, str | None]:
    """The search space and the file it came from (None when inline), its planner names checked."""
    if isinstance(value, dict):
        space, file, field = SearchSpace.from_dict(value, file=f.file), None, "space.parameters.planner.choices"
    elif not isinstance(value, str):
        raise f.error("space", "expected a space file or an inline mapping")
    else:
        for candidate in (base / value, CONFIGS_DIR / value, CONFIGS_DIR / "spaces" / value):
            if candidate.is_file():
                space, file, field = SearchSpace.load(candidate), str(candidate), "parameters.planner.choices"
                break
        else:
            raise f.error("space", f"space file {value!r} not found (looked next to the config and in configs/)")
    if "planner" in space.names:
        check_planner_names(space.parameters[space.names.index("planner")].choices,
                            file=file or str(f.file), field=field)
    return space, file


def load_config(path: str | Path, overrides: dict[str, Any] | None = None) -> RunConfig:
    """The config file at ``path``; ``overrides`` replace its top-level fields (None values are ignored)."""
    path = Path(path)
    data = load_yaml(path)
    f = Fields(data, path)
    if overrides:
        given = {k: v for k, v in overrides.items() if v is not None}
        if given.get("collision", "vamp") != "vamp":
            # a run tuned under VAMP, evaluated on another model: its vamp options no longer apply
            f.data = {k: v for k, v in f.data.items() if k != "vamp"}
        f.data = {**f.data, **given}
    f.reject_unknown(TOP_FIELDS)
    base = path.parent
    problems = _resolve_problems(f.require("problems"), f, base)
    loss = _loss(f, path)
    min_budget, max_budget, eta, iterations = _budgets(f.sub("budgets"))
    opt = _optimizer(f.sub("optimizer", default={}), base, min_budget, max_budget, eta, iterations)
    space, space_file = _space(f.get("space", "speed.yaml"), f, base)
    engine = f.str("engine", default="auto", choices=list(ENGINES))
    workers = f.number("workers", default=os.cpu_count() or 1, integer=True, low=1)
    output = Path(os.path.normpath(base / f.str("output", default=f"../runs/{path.stem}")))
    representation = f.str("representation", default="mesh", choices=list(REPRESENTATIONS))
    collision = f.str("collision", default="mesh", choices=list(COLLISION_MODELS))
    memory = f.number("memory_limit_mb", default=None, integer=True, low=256)
    executor, scheduler = _executor(f.sub("executor", default={}))
    validate = _validate_paths(f, collision)
    vamp = _vamp_options(f, collision)
    robot = f.str("robot", default=None)
    if robot is not None:
        robot = str((base / robot).resolve())
    return RunConfig(
        file=str(path), problems=problems, loss=loss, min_budget=min_budget, max_budget=max_budget,
        eta=eta, **opt, space=space, engine=engine, workers=int(workers), output=output,
        representation=representation, memory_limit_mb=memory,
        octomap_resolution=float(f.number("octomap_resolution", default=DEFAULT_OCTOMAP_RESOLUTION, low=0,
                                          strict_low=True)),
        max_runs=int(f.number("max_runs", default=1000, integer=True, low=1)),
        simplify_time=float(f.number("simplify_time", default=1.0, low=0, strict_low=True)),
        segment_fraction=float(f.number("segment_fraction", default=DEFAULT_SEGMENT_FRACTION, low=0, strict_low=True)),
        robot=robot, collision=collision, executor=executor, scheduler=scheduler,
        validate_paths=validate, space_file=space_file, check_rate=_deterministic(f, loss), vamp=vamp,
        test_budget=_optional_float(f.number("test_budget", default=None, low=MIN_BUDGET, high=MAX_BUDGET)))


def _loss(f: Fields, path: Path):
    """``loss:``, a name or a mapping of the loss's settings."""
    loss_value = f.require("loss")
    if isinstance(loss_value, str):
        loss_value = {"name": loss_value}
    lf = Fields(loss_value, path, "loss")
    lf.reject_unknown(LOSS_FIELDS)
    return get_loss(lf.str("name"), q=lf.get("q"), l_max=lf.get("l_max"), m=lf.get("m"), file=str(path))


def _budgets(bf: Fields) -> tuple[float, float, int, int | None]:
    """(min, max, eta, iterations or None) of ``budgets:``; iterations set min = max / eta^iterations."""
    bf.reject_unknown(BUDGET_FIELDS)
    eta = bf.number("eta", default=3, integer=True, low=2, high=100)
    max_budget = float(bf.number("max", low=MIN_BUDGET, high=MAX_BUDGET))
    iterations = None
    if bf.has("iterations"):
        if bf.has("min"):
            raise bf.error("iterations", "give min or iterations, not both")
        iterations = int(bf.number("iterations", integer=True, low=1))
        # min = max / eta^iterations: the largest count that keeps min at or above the floor
        most = math.floor(math.log(max_budget / MIN_BUDGET) / math.log(eta) + 1e-9)
        if iterations > most:
            raise bf.error("iterations", f"{iterations} makes the smallest budget {max_budget:g} / {eta}^"
                                         f"{iterations} s, below {MIN_BUDGET:g} s; at most {most} for max "
                                         f"{max_budget:g}, eta {eta}")
        min_budget, iterations = from_iterations_budgets(max_budget, iterations, int(eta))
    else:
        min_budget = float(bf.number("min", default=max_budget, low=MIN_BUDGET, high=MAX_BUDGET))
    if min_budget > max_budget:
        raise bf.error("min", f"{min_budget} is larger than max {max_budget}")
    return min_budget, max_budget, int(eta), iterations


def _optimizer(of: Fields, base: Path, min_budget: float, max_budget: float, eta: int,
               iterations: int | None) -> dict[str, Any]:
    """``optimizer:`` as RunConfig's fields (optimizer, seed, brackets, n_configs, confirm, bohb, warm start)."""
    of.reject_unknown(OPTIMIZER_FIELDS | BOHB_FIELDS)
    optimizer = of.str("name", default="bohb", choices=list(OPTIMIZERS))
    seed = of.number("seed", default=0, integer=True, low=0)
    # budgets.iterations is also the number of Hyperband iterations, unless brackets says otherwise
    brackets = of.number("brackets", default=iterations, integer=True, low=1)
    n_configs = of.number("n_configs", default=None, integer=True, low=1)
    # evaluations at the largest budget a configuration needs to be the incumbent (optimizers.base)
    confirm = of.number("confirm", default=DEFAULT_CONFIRM, integer=True, low=1, high=10)
    bohb = {k: of.get(k) for k in BOHB_FIELDS if of.has(k)}
    if bohb and optimizer != "bohb":
        raise of.error(sorted(bohb)[0], f"is a BOHB setting, but the optimizer is {optimizer}")
    warm_start = _warm_start(of, base, optimizer)
    warm_start_first = of.number("warm_start_first", default=WARM_FIRST, integer=True, low=0, high=100)
    # both only act on the earlier runs' results: without them a setting would be silently ignored
    for name in ("warm_start_first", "warm_trust_early"):
        if of.has(name) and not warm_start:
            raise of.error(name, "needs optimizer.warm_start (the earlier runs to take them from)")
    if n_configs is not None and optimizer != "random":
        raise of.error("n_configs", "is for the random optimizer; Hyperband/BOHB use brackets")
    _check_schedule_size(of, optimizer, min_budget, max_budget, eta, brackets, n_configs)
    return {"optimizer": optimizer, "seed": int(seed), "brackets": brackets, "n_configs": n_configs,
            "confirm": int(confirm), "bohb": bohb, "warm_start": warm_start, "warm_start_first": warm_start_first}


def _executor(ef: Fields) -> tuple[str, str | None]:
    """``executor:``: its kind and, for Dask, the scheduler's address (checked, not contacted)."""
    ef.reject_unknown(EXECUTOR_FIELDS)
    executor = ef.str("kind", default="local", choices=list(EXECUTORS))
    scheduler = ef.str("scheduler", default=None)
    if executor == "dask" and not scheduler:
        raise ef.error("scheduler", "missing: the Dask scheduler's address, e.g. tcp://host:8786")
    if executor == "local" and scheduler:
        raise ef.error("scheduler", "is for kind: dask")
    if scheduler:
        try:
            parse_scheduler(scheduler)
        except UserError as exc:
            raise ef.error("scheduler", exc.detail) from None
    return executor, scheduler


def _check_schedule_size(of: Fields, optimizer: str, min_budget: float, max_budget: float, eta: int,
                         brackets: int | None, n_configs: int | None) -> None:
    """At most :data:`MAX_EVALUATIONS` evaluations, counted without building the schedule."""
    if optimizer == "random":
        size, key = n_configs or 0, "n_configs"
    else:
        size, key = schedule_size(min_budget, max_budget, eta, brackets), "brackets"
    if size > MAX_EVALUATIONS:
        given = f"{key} {brackets if key == 'brackets' else n_configs}" if of.has(key) else "the budgets"
        raise of.error(key, f"{given} plan {size:,} evaluations, more than {MAX_EVALUATIONS:,}; "
                            "use fewer brackets or a smaller max/min budget ratio")


def _optional_float(value) -> float | None:
    return None if value is None else float(value)


def run_config_dict(cfg: RunConfig) -> dict[str, Any]:
    """The run config as a self-contained config file: absolute paths, the space inline."""
    out: dict[str, Any] = {
        "problems": [str(Path(p).resolve()) for p in cfg.problems],
        "loss": dict(cfg.loss.params()),
        "budgets": {"min": cfg.min_budget, "max": cfg.max_budget, "eta": cfg.eta},
        "optimizer": {"name": cfg.optimizer, "seed": cfg.seed, **cfg.bohb},
        "space": cfg.space.to_dict(),
        "engine": cfg.engine,
        "workers": cfg.workers,
        "output": str(Path(cfg.output).resolve()),
        "representation": cfg.representation,
        "collision": cfg.collision,
        "octomap_resolution": cfg.octomap_resolution,
        "max_runs": cfg.max_runs,
        "simplify_time": cfg.simplify_time,
        "segment_fraction": cfg.segment_fraction,
    }
    if cfg.brackets is not None:
        out["optimizer"]["brackets"] = cfg.brackets
    if cfg.n_configs is not None:
        out["optimizer"]["n_configs"] = cfg.n_configs
    if cfg.confirm != 1:
        out["optimizer"]["confirm"] = cfg.confirm
    if cfg.memory_limit_mb is not None:
        out["memory_limit_mb"] = cfg.memory_limit_mb
    if cfg.robot:
        out["robot"] = str(cfg.robot)
    if cfg.validate_paths is not None:
        out["validate_paths"] = {"factor": cfg.validate_paths}
    if cfg.test_budget is not None:
        out["test_budget"] = cfg.test_budget
    if cfg.check_rate is not None:
        out["deterministic"] = {"checks_per_second": cfg.check_rate}
    if cfg.collision == "vamp":
        out["vamp"] = _vamp_dict(cfg.vamp)
    out["executor"] = {"kind": cfg.executor, **({"scheduler": cfg.scheduler} if cfg.scheduler else {})}
    return out


def write_run_config(cfg: RunConfig) -> Path:
    """Write ``run.yaml`` into the run's output directory, atomically."""
    out = Path(cfg.output)
    out.mkdir(parents=True, exist_ok=True)
    path = out / RUN_CONFIG
    text = (f"# The run config of {cfg.file}, paths made absolute (written by hyperplan optimize).\n"
            + yaml.safe_dump(run_config_dict(cfg), sort_keys=False))
    atomic_write_text(path, text)
    return path


def load_run(run_dir: str | Path | None, run_config: str | Path | None = None,
             overrides: dict[str, Any] | None = None) -> RunConfig:
    """The RunConfig of a run directory (its ``run.yaml``, or ``run_config`` when given), with ``overrides``."""
    overrides = dict(overrides or {})
    if run_dir is not None:
        overrides["output"] = str(Path(run_dir).resolve())
    if run_config is not None:
        return load_config(run_config, overrides=overrides)
    if run_dir is None:
        raise UserError("give a run directory or --run-config")
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise UserError("no such run directory", file=str(run_dir))
    path = run_dir / RUN_CONFIG
    if not path.is_file():
        raise UserError(f"no {RUN_CONFIG} (runs from before it was written): pass --run-config "
                        "CONFIG.yaml, the config the run was made with", file=str(run_dir))
    return load_config(path, overrides=overrides)


def _deterministic(f: Fields, loss: Loss) -> float | None:
    """``deterministic``: the checks-per-second rate, or None (wall time)."""
    value = f.get("deterministic", False)
    if value is None or value is False:
        return None
    if value is True:
        rate = DEFAULT_CHECK_RATE
    elif isinstance(value, dict):
        df = f.sub("deterministic")
        df.reject_unknown({"checks_per_second"})
        rate = float(df.number("checks_per_second", default=DEFAULT_CHECK_RATE, low=1, high=1e9))
    else:
        raise f.error("deterministic", f"expected true, false or {{checks_per_second: N}}, got {short_repr(value)}")
    if loss.mode != "speed":
        # C_q reads each run's cost over wall-clock time: no work counter stands in for it
        raise f.error("deterministic", f"is for the speed losses (L_q, D_q), not {loss.name}")
    return rate


def _vamp_options(f: Fields, collision: str) -> VampOptions:
    if not f.has("vamp"):
        return VampOptions()
    if collision != "vamp":
        raise f.error("vamp", f"is for collision: vamp, not {collision}")
    vf = f.sub("vamp")
    vf.reject_unknown({"padding", "self_check", "lazy"})
    default = VampOptions()
    own = vf.get("self_check", default.self_check)
    if not isinstance(own, bool):
        if not isinstance(own, list) or not own or not all(isinstance(x, str) for x in own):
            raise vf.error("self_check", f"expected true, false or a list of link names, got {short_repr(own)}")
        own = tuple(own)
    lazy = vf.get("lazy", default.lazy)
    if not isinstance(lazy, bool):
        raise vf.error("lazy", f"expected true or false, got {short_repr(lazy)}")
    return VampOptions(float(vf.number("padding", default=default.padding, low=0, high=0.5)), own, lazy)


def _vamp_dict(v: VampOptions) -> dict[str, Any]:
    own = v.self_check
    return {"padding": v.padding, "self_check": own if isinstance(own, bool) else list(own), "lazy": v.lazy}


def _validate_paths(f: Fields, collision: str = "mesh") -> float | None:
    # VAMP's spheres are not conservative: its solutions are re-validated on the meshes unless
    # validate_paths: false says otherwise (at the motion validator's resolution: hyperplan.planning.validation)
    vamp = collision == "vamp"
    factor = VAMP_VALIDATION_FACTOR if vamp else VALIDATION_FACTOR
    value = f.get("validate_paths", vamp)
    if isinstance(value, bool):
        return factor if value else None
    if not isinstance(value, dict):
        raise f.error("validate_paths", f"expected true, false or {{factor: N}}, got {short_repr(value)}")
    vf = f.sub("validate_paths")
    vf.reject_unknown({"factor"})
    return float(vf.number("factor", default=factor, low=1))


def _warm_start(of: Fields, base: Path, optimizer: str) -> list[str]:
    """``optimizer.warm_start``: earlier run directories (relative to the config file)."""
    if not of.has("warm_start"):
        return []
    value = of.get("warm_start")
    dirs = of.strings("warm_start") if not isinstance(value, str) else [value]
    if optimizer != "bohb":
        raise of.error("warm_start", f"is for the bohb optimizer, not {optimizer}")
    out = []
    for d in dirs:
        path = Path(os.path.normpath(base / d))
        if not path.is_dir():
            raise of.error("warm_start", f"run directory {d!r} not found ({path})")
        out.append(str(path))
    return out
