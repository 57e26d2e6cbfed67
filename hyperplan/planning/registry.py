"""Planner registry: the planners and typed, bounded parameters one engine offers.

Both engines' registries come from :mod:`hyperplan.planning.catalog`.
Parameter names are OMPL's ParamSet names, so a configuration reads the same
for every engine. A planner or parameter the engine does not know is an
error listing the valid ones; nothing is looked up with ``eval`` or
``getattr`` on a user-supplied name. ``projection`` is HyperPlan's own
parameter (the paper's appendix): ``shoulder`` (the robot's two projection
joints) or ``end_effector`` (FK position of the end effector).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from ..errors import UserError
from .catalog import DEFAULT_PROJECTION, PROJECTIONS, Entry, on_engine


@dataclass(frozen=True)
class ParamSpec:
    name: str
    type: str  # float, int, bool, choice
    setter: str  # method name on the OMPL class (engine-specific)
    choices: tuple[str, ...] = ()
    low: float | None = None
    high: float | None = None
    #: the value OMPL's planner starts with (None: not read; see the engines' registries)
    default: Any = None
    #: OMPL's range suggestion ("low:step:high", "low:high" or "0,1"): a hint for tuning, not a limit
    suggested: str = ""
    #: OMPL keeps the parameter but ignores its value (the catalogue's ``inert``)
    inert: bool = False

    def parse(self, value: Any, planner: str) -> Any:
        """The value as this parameter's type, from YAML or a ``--param k=v`` string."""
        where = f"planner {planner}: parameter {self.name}"
        if self.type == "bool":
            if isinstance(value, bool):
                return value
            if isinstance(value, (int, float)) and value in (0, 1):
                return bool(value)
            if isinstance(value, str) and value.lower() in ("true", "false", "1", "0", "yes", "no"):
                return value.lower() in ("true", "1", "yes")
            raise UserError(f"{where}: expected true or false, got {value!r}")
        if self.type == "choice":
            if value not in self.choices:
                raise UserError(f"{where}: expected one of {', '.join(self.choices)}, got {value!r}")
            return value
        try:
            if self.type == "int":
                if isinstance(value, float) and not value.is_integer():
                    raise ValueError
                number = int(value) if not isinstance(value, str) else int(value, 10)
            else:
                number = float(value)
        except (TypeError, ValueError):
            raise UserError(f"{where}: expected {'an integer' if self.type == 'int' else 'a number'}, "
                            f"got {value!r}") from None
        if isinstance(value, bool):
            raise UserError(f"{where}: expected a number, got {value!r}")
        if (self.low is not None and number < self.low) or (self.high is not None and number > self.high):
            raise UserError(f"{where}: {number} is outside {self.bounds_text()}")
        return number

    def bounds_text(self) -> str:
        """``[0, 1]``, ``[1, inf)`` or ``(-inf, 5]``: the values the catalogue allows."""
        low = "(-inf" if self.low is None else f"[{self.low:g}"
        high = "inf)" if self.high is None else f"{self.high:g}]"
        return f"{low}, {high}"


@dataclass(frozen=True)
class PlannerSpec:
    name: str
    params: dict[str, ParamSpec]
    projection: bool = False  # needs a projection evaluator
    optimizing: bool = False  # anytime, asymptotically (near-)optimal
    multithreaded: bool = False  # plans in several threads (OMPL's specs): its work varies run to run

    def parse_params(self, values: dict[str, Any]) -> dict[str, Any]:
        unknown = [k for k in values if k not in self.params]
        if unknown:
            valid = ", ".join(sorted(self.params)) or "none"
            raise UserError(f"planner {self.name} has no parameter {unknown[0]!r}; valid: {valid}")
        return {k: self.params[k].parse(v, self.name) for k, v in values.items()}


class Registry:
    """The planners one engine offers."""

    def __init__(self, engine: str, planners: list[PlannerSpec]):
        self.engine = engine
        self._planners = {p.name: p for p in planners}

    def names(self) -> list[str]:
        return list(self._planners)

    def __contains__(self, name: str) -> bool:
        return name in self._planners

    def get(self, name: str) -> PlannerSpec:
        if name not in self._planners:
            raise UserError(f"the {self.engine} engine has no planner {name!r}; "
                            f"valid: {', '.join(sorted(self._planners))}")
        return self._planners[name]


def catalog_spec(entry: Entry, engine: str) -> PlannerSpec:
    """A catalogue entry as ``engine`` offers it: on the Python engine, the parameters the wheel has a setter for."""
    specs = [ParamSpec(p.name, p.type, p.wheel, low=p.low, high=p.high, default=p.default, inert=p.inert)
             for p in entry.params if engine != "python" or p.wheel]
    if entry.projection:
        specs.append(ParamSpec("projection", "choice", "", choices=PROJECTIONS, default=DEFAULT_PROJECTION))
    return PlannerSpec(entry.name, {s.name: s for s in specs}, projection=entry.projection,
                       optimizing=entry.optimizing, multithreaded=entry.multithreaded)


def python_registry() -> Registry:
    """What the ``ompl`` wheel binds, from the catalogue (tests/planning/test_planner_catalog.py calls every setter)."""
    return Registry("python", [catalog_spec(e, "python") for e in on_engine("python")])


def with_defaults(registry: Registry, defaults: dict[str, dict[str, Any]]) -> Registry:
    """``registry`` with each parameter's ``default`` from ``defaults[planner][param]``."""
    specs = []
    for name in registry.names():
        spec = registry.get(name)
        given = defaults.get(name, {})
        params = {k: replace(p, default=given.get(k, p.default)) for k, p in spec.params.items()}
        specs.append(replace(spec, params=params))
    return Registry(registry.engine, specs)


def registry_to_dict(registry: Registry) -> dict:
    return {"engine": registry.engine, "planners": [
        {"name": spec.name, "projection": spec.projection, "optimizing": spec.optimizing,
         "multithreaded": spec.multithreaded,
         "params": [{"name": p.name, "type": p.type, "setter": p.setter, "choices": list(p.choices),
                     "low": p.low, "high": p.high, "default": p.default, "suggested": p.suggested,
                     "inert": p.inert}
                    for p in spec.params.values()]}
        for spec in (registry.get(n) for n in registry.names())]}


def registry_from_dict(data: dict) -> Registry:
    specs = [PlannerSpec(p["name"], {q["name"]: ParamSpec(q["name"], q["type"], q["setter"], tuple(q["choices"]),
                                                          q["low"], q["high"], q.get("default"),
                                                          q.get("suggested", ""), q.get("inert", False))
                                 for q in p["params"]},
                         projection=p["projection"], optimizing=p["optimizing"],
                         multithreaded=p.get("multithreaded", False)) for p in data["planners"]]
    return Registry(data["engine"], specs)
