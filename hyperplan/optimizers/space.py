"""Conditional search spaces: parameters, conditions, a fixed vector encoding.

A :class:`SearchSpace` is an ordered list of parameters. Each parameter has a
kind (``float``, ``int``, ``bool``, ``categorical``), a default and optionally
a condition ``active_when`` saying for which values of one or more parent
parameters it is used. Parents must be ``categorical`` or ``bool``; several
parents in one condition must all hold (AND); a child of an inactive parent
is inactive. Conditions may nest (a child of a child) but may not form a
cycle.

YAML format (``SearchSpace.load(path)``; ``to_dict``/``from_dict`` use the
same structure)::

    name: speed                      # optional, a label
    description: ...                 # optional, free text
    parameters:                      # required, ordered; the order is the
                                     # order of the vector encoding
      planner:
        type: categorical
        choices: [PRM, RRT, RRTConnect]   # non-empty, no duplicates;
                                          # strings, numbers or booleans
        default: RRTConnect
      range:
        type: float                  # float | int | bool | categorical
        low: 1                       # float, int: required, low < high
        high: 500
        log: true                    # float, int: optional, default false;
                                     # needs low > 0
        default: 2.0                 # required for every type, in range
        active_when:                 # optional: parent -> allowed values
          planner: [RRT, RRTConnect]
      intermediate_states:
        type: bool
        default: false
        active_when: {planner: [RRT, RRTConnect]}

Keys not listed here are errors, as are duplicate keys.

Vector encoding (``encode``/``decode``), one dimension per parameter in the
declared order:

* float: ``(x - low) / (high - low)`` in [0, 1], or the same on ``log x``;
* int: the integer ``k`` owns the cell ``[k - 0.5, k + 0.5]`` (on a log
  axis for ``log: true``) scaled to [0, 1], so every integer gets an equal
  share of the unit interval (of its log) and decoding rounds to the right
  integer; ``k`` is encoded inside its own cell;
* bool and categorical: the index of the value (``False`` = 0, ``True`` = 1);
* NaN for an inactive parameter.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from hyperplan.errors import UserError
from hyperplan.yamlio import parse_yaml

__all__ = [
    "Bool",
    "Categorical",
    "Float",
    "Int",
    "Parameter",
    "SearchSpace",
    "load",
]

Scalar = str | int | float | bool
_MISSING = object()


def _same(a: Any, b: Any) -> bool:
    """Equality that keeps ``True`` apart from ``1`` and ``False`` from ``0``."""
    if isinstance(a, (bool, np.bool_)) or isinstance(b, (bool, np.bool_)):
        return isinstance(a, (bool, np.bool_)) and isinstance(b, (bool, np.bool_)) and bool(a) == bool(b)
    return a == b


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def _is_integer(x: Any) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))


def _fmt(values: Iterable[Any]) -> str:
    return "[" + ", ".join(_show(v) for v in values) + "]"


def _show(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


# --------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Parameter:
    """Base of the four parameter kinds.

    ``active_when`` maps a parent name to the tuple of parent values for which
    this parameter is active (all entries must hold). Subclasses implement the
    unit encoding of one value.
    """

    name: str
    default: Any
    active_when: Mapping[str, tuple] = field(default_factory=dict)

    kind = "parameter"

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise UserError(f"a parameter name must be a non-empty string, got {self.name!r}")
        if not isinstance(self.active_when, Mapping):
            raise UserError(
                f"active_when must map parent names to lists of values, got {type(self.active_when).__name__}",
                field=self.name,
            )
        cond: dict[str, tuple] = {}
        for parent, values in self.active_when.items():
            if not isinstance(parent, str) or not parent:
                raise UserError(f"active_when: a parent name must be a non-empty string, got {parent!r}", field=self.name)
            if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
                raise UserError(
                    f"active_when: {parent}: expected a list of values, got {values!r}", field=self.name
                )
            values = tuple(values)
            if not values:
                raise UserError(f"active_when: {parent}: the list of values is empty", field=self.name)
            cond[parent] = values
        object.__setattr__(self, "active_when", cond)
        self._check()

    # --- to be provided by subclasses
    def _check(self) -> None:
        raise NotImplementedError

    def check_value(self, value: Any) -> Any:
        """Return ``value`` in canonical Python type, or raise UserError."""
        raise NotImplementedError

    def to_unit(self, value: Any) -> float:
        raise NotImplementedError

    def from_unit(self, u: float) -> Any:
        raise NotImplementedError

    @property
    def cardinality(self) -> int:
        """Number of values of a categorical/bool parameter, 0 for numbers."""
        return 0

    def describe(self) -> str:
        raise NotImplementedError

    def _dict(self) -> dict:
        raise NotImplementedError

    def to_dict(self) -> dict:
        d = {"type": self.kind, **self._dict()}
        if self.active_when:
            d["active_when"] = {p: list(v) for p, v in self.active_when.items()}
        return d

    def with_condition(self, active_when: Mapping[str, tuple]) -> Parameter:
        return type(self)(**{**self._fields(), "active_when": dict(active_when)})

    def _fields(self) -> dict:
        raise NotImplementedError


def _check_bounds(p: _Bounded, integer: bool) -> None:
    what = "an integer" if integer else "a number"
    ok = _is_integer if integer else _is_number
    for key in ("low", "high"):
        v = getattr(p, key)
        if not ok(v) or (not integer and not math.isfinite(v)):
            raise UserError(f"{key} must be {what}, got {v!r}", field=p.name)
    if not isinstance(p.log, (bool, np.bool_)):
        raise UserError(f"log must be true or false, got {p.log!r}", field=p.name)
    if p.low >= p.high:
        raise UserError(f"low must be less than high, got low = {p.low}, high = {p.high}", field=p.name)
    if p.log and p.low <= 0:
        raise UserError(f"log scale needs low > 0, got low = {p.low}", field=p.name)
    if not ok(p.default) or (not integer and not math.isfinite(p.default)):
        raise UserError(f"default must be {what}, got {p.default!r}", field=p.name)
    if not p.low <= p.default <= p.high:
        raise UserError(f"default {p.default} is outside [{p.low}, {p.high}]", field=p.name)


@dataclass(frozen=True, init=False)
class _Bounded(Parameter):
    """What Float and Int share: ``[low, high]``, optionally on a log scale."""

    low: Any = 0
    high: Any = 1
    log: bool = False
    _cast = float  # the Python type bounds and default are stored as

    def __init__(self, name: str, low, high, default, *, log: bool = False,
                 active_when: Mapping[str, Sequence] | None = None):
        object.__setattr__(self, "low", low)
        object.__setattr__(self, "high", high)
        object.__setattr__(self, "log", log)
        Parameter.__init__(self, name, default, dict(active_when or {}))

    def _check(self) -> None:
        _check_bounds(self, integer=self._cast is int)
        for key in ("low", "high", "default"):
            object.__setattr__(self, key, self._cast(getattr(self, key)))
        object.__setattr__(self, "log", bool(self.log))

    def describe(self) -> str:
        return f"{self.kind} in [{self.low}, {self.high}]" + (" (log)" if self.log else "")

    def _dict(self) -> dict:
        d: dict = {"low": self.low, "high": self.high}
        if self.log:
            d["log"] = True
        d["default"] = self.default
        return d

    def _fields(self) -> dict:
        return dict(name=self.name, low=self.low, high=self.high, default=self.default, log=self.log,
                    active_when=self.active_when)


@dataclass(frozen=True, init=False)
class Float(_Bounded):
    """A real number in ``[low, high]``, uniform or on a log scale."""

    kind = "float"
    _cast = float

    def check_value(self, value: Any) -> float:
        if not _is_number(value) or not math.isfinite(value):
            raise UserError(f"expected a number in [{self.low}, {self.high}], got {value!r}", field=self.name)
        if not self.low <= value <= self.high:
            raise UserError(f"{value} is outside [{self.low}, {self.high}]", field=self.name)
        return float(value)

    def to_unit(self, value: Any) -> float:
        if self.log:
            lo, hi = math.log(self.low), math.log(self.high)
            return (math.log(value) - lo) / (hi - lo)
        return (value - self.low) / (self.high - self.low)

    def from_unit(self, u: float) -> float:
        u = float(u)
        if u <= 0.0:
            return self.low
        if u >= 1.0:
            return self.high
        if self.log:
            lo, hi = math.log(self.low), math.log(self.high)
            x = math.exp(lo + u * (hi - lo))
        else:
            x = self.low + u * (self.high - self.low)
        return min(max(x, self.low), self.high)


@dataclass(frozen=True, init=False)
class Int(_Bounded):
    """An integer in ``[low, high]``, uniform or on a log scale."""

    kind = "int"
    _cast = int

    def _edges(self) -> tuple[float, float]:
        if self.log:
            return math.log(self.low - 0.5), math.log(self.high + 0.5)
        return self.low - 0.5, self.high + 0.5

    def check_value(self, value: Any) -> int:
        if not _is_integer(value):
            raise UserError(f"expected an integer in [{self.low}, {self.high}], got {value!r}", field=self.name)
        if not self.low <= value <= self.high:
            raise UserError(f"{value} is outside [{self.low}, {self.high}]", field=self.name)
        return int(value)

    def to_unit(self, value: Any) -> float:
        lo, hi = self._edges()
        x = math.log(value) if self.log else float(value)
        return (x - lo) / (hi - lo)

    def from_unit(self, u: float) -> int:
        u = min(max(float(u), 0.0), 1.0)
        lo, hi = self._edges()
        x = lo + u * (hi - lo)
        if self.log:
            x = math.exp(x)
        k = math.floor(x + 0.5)
        return int(min(max(k, self.low), self.high))



@dataclass(frozen=True)
class Categorical(Parameter):
    """One of a non-empty list of distinct values (strings, numbers, booleans)."""

    choices: tuple = ()
    kind = "categorical"

    def __init__(self, name: str, choices: Sequence[Scalar], default: Scalar, *,
                 active_when: Mapping[str, Sequence] | None = None):
        object.__setattr__(self, "choices", choices)
        Parameter.__init__(self, name, default, dict(active_when or {}))

    def _check(self) -> None:
        choices = self.choices
        if isinstance(choices, (str, bytes)) or not isinstance(choices, Iterable):
            raise UserError(f"choices must be a list, got {choices!r}", field=self.name)
        choices = tuple(choices)
        if not choices:
            raise UserError("choices is empty; expected at least one value", field=self.name)
        for c in choices:
            if not isinstance(c, (str, int, float, bool)):
                raise UserError(f"choices must be strings, numbers or booleans, got {c!r}", field=self.name)
        for i, c in enumerate(choices):
            if any(_same(c, d) for d in choices[:i]):
                raise UserError(f"choice {_show(c)} is listed twice", field=self.name)
        object.__setattr__(self, "choices", choices)
        if self.index(self.default) is None:
            raise UserError(f"default {_show(self.default)} is not one of the choices {_fmt(choices)}",
                            field=self.name)
        object.__setattr__(self, "default", choices[self.index(self.default)])

    def index(self, value: Any) -> int | None:
        for i, c in enumerate(self.choices):
            if _same(c, value):
                return i
        return None

    def check_value(self, value: Any) -> Any:
        i = self.index(value)
        if i is None:
            raise UserError(f"{_show(value)} is not one of {_fmt(self.choices)}", field=self.name)
        return self.choices[i]

    def to_unit(self, value: Any) -> float:
        return float(self.index(value))

    def from_unit(self, u: float) -> Any:
        i = int(math.floor(float(u) + 0.5))
        return self.choices[min(max(i, 0), len(self.choices) - 1)]

    @property
    def cardinality(self) -> int:
        return len(self.choices)

    def describe(self) -> str:
        return f"one of {_fmt(self.choices)}"

    def _dict(self) -> dict:
        return {"choices": list(self.choices), "default": self.default}

    def _fields(self) -> dict:
        return dict(name=self.name, choices=self.choices, default=self.default, active_when=self.active_when)


@dataclass(frozen=True)
class Bool(Categorical):
    """``false`` or ``true`` (encoded 0 and 1)."""

    kind = "bool"

    def __init__(self, name: str, default: bool, *, active_when: Mapping[str, Sequence] | None = None):
        if not isinstance(default, (bool, np.bool_)):
            raise UserError(f"default must be true or false, got {default!r}", field=name)
        Categorical.__init__(self, name, (False, True), bool(default), active_when=active_when)

    def check_value(self, value: Any) -> bool:
        if not isinstance(value, (bool, np.bool_)):
            raise UserError(f"expected true or false, got {value!r}", field=self.name)
        return bool(value)

    def describe(self) -> str:
        return "true or false"

    def _dict(self) -> dict:
        return {"default": self.default}

    def _fields(self) -> dict:
        return dict(name=self.name, default=self.default, active_when=self.active_when)


_KINDS: dict[str, type[Parameter]] = {"float": Float, "int": Int, "bool": Bool, "categorical": Categorical}
_KEYS = {
    "float": ("type", "low", "high", "log", "default", "active_when"),
    "int": ("type", "low", "high", "log", "default", "active_when"),
    "bool": ("type", "default", "active_when"),
    "categorical": ("type", "choices", "default", "active_when"),
}




# --------------------------------------------------------------------------
# The space
# --------------------------------------------------------------------------


class SearchSpace:
    """An ordered set of parameters with conditions; see the module docstring."""

    def __init__(self, parameters: Sequence[Parameter], *, name: str | None = None,
                 description: str | None = None):
        params = list(parameters)
        if not params:
            raise UserError("parameters is empty; expected at least one parameter")
        by_name: dict[str, Parameter] = {}
        for p in params:
            if not isinstance(p, Parameter):
                raise TypeError(f"expected a Parameter, got {p!r}")
            if p.name in by_name:
                raise UserError(f"parameter {p.name!r} is declared twice", field=p.name)
            by_name[p.name] = p
        for p in params:
            for parent, values in p.active_when.items():
                if parent == p.name:
                    raise UserError(f"active_when: {parent}: a parameter cannot depend on itself", field=p.name)
                if parent not in by_name:
                    raise UserError(f"active_when: unknown parent {parent!r}; known parameters: "
                                    f"{', '.join(by_name)}", field=p.name)
                q = by_name[parent]
                if not isinstance(q, Categorical):
                    raise UserError(f"active_when: parent {parent!r} is a {q.kind} parameter; conditions "
                                    f"need a categorical or bool parent", field=p.name)
                for v in values:
                    if q.index(v) is None:
                        raise UserError(f"active_when: {parent} cannot be {_show(v)}; it is {q.describe()}",
                                        field=p.name)
        self._params = params
        self._by_name = by_name
        self._index = {p.name: i for i, p in enumerate(params)}
        self._order = self._topological_order()
        self.name = name
        self.description = description

    def _topological_order(self) -> list[int]:
        state: dict[str, int] = {}  # 1 = visiting, 2 = done
        order: list[int] = []

        def visit(name: str, path: list[str]) -> None:
            if state.get(name) == 2:
                return
            if state.get(name) == 1:
                cycle = path[path.index(name):] + [name]
                raise UserError("active_when: the conditions form a cycle: " + " -> ".join(cycle),
                                field=name)
            state[name] = 1
            for parent in self._by_name[name].active_when:
                visit(parent, path + [name])
            state[name] = 2
            order.append(self._index[name])

        for p in self._params:
            visit(p.name, [])
        return order

    # --- container protocol
    @property
    def parameters(self) -> tuple[Parameter, ...]:
        return tuple(self._params)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self._params)

    @property
    def dims(self) -> int:
        return len(self._params)

    @property
    def cardinalities(self) -> np.ndarray:
        """Per dimension: number of values for categorical/bool, 0 for numbers."""
        return np.array([p.cardinality for p in self._params], dtype=int)

    def __len__(self) -> int:
        return len(self._params)

    def __iter__(self) -> Iterator[Parameter]:
        return iter(self._params)

    def __contains__(self, name: object) -> bool:
        return name in self._by_name

    def __getitem__(self, name: str) -> Parameter:
        return self._by_name[name]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, SearchSpace) and self.to_dict() == other.to_dict()

    def __repr__(self) -> str:
        return f"SearchSpace({', '.join(self.names)})"

    # --- activity
    def _active_flags(self, value_of) -> list[bool]:
        """Activity of every parameter; ``value_of(i)`` gives the value of an active one."""
        active = [False] * len(self._params)
        values: dict[str, Any] = {}
        for i in self._order:
            p = self._params[i]
            ok = True
            for parent, allowed in p.active_when.items():
                j = self._index[parent]
                if active[j] and values[parent] is _MISSING:
                    raise UserError(f"missing value for parameter {parent!r}, which decides whether "
                                    f"{p.name!r} is active", field=parent)
                if not active[j] or not any(_same(values[parent], a) for a in allowed):
                    ok = False
                    break
            active[i] = ok
            if ok:
                values[p.name] = value_of(i)
        return active

    def active_names(self, config: Mapping[str, Any]) -> list[str]:
        """Names of the parameters active under ``config`` (declared order).

        Only the values of parents are looked at (unchecked); a missing
        active parent is a UserError.
        """
        flags = self._active_flags(lambda i: config.get(self._params[i].name, _MISSING))
        return [p.name for p, a in zip(self._params, flags) if a]

    def is_active(self, name: str, config: Mapping[str, Any]) -> bool:
        return name in self.active_names(config)

    def _condition_text(self, p: Parameter) -> str:
        return " and ".join(f"{parent} in {_fmt(v)}" for parent, v in p.active_when.items())

    # --- configurations
    def validate(self, config: Mapping[str, Any], *, file: str | None = None) -> dict[str, Any]:
        """Check ``config``; return it with canonical Python types.

        Unknown parameters, missing active parameters, values of inactive
        parameters and values out of range are UserErrors.
        """
        if not isinstance(config, Mapping):
            raise UserError(f"a configuration must be a mapping, got {type(config).__name__}", file=file)
        for key in config:
            if key not in self._by_name:
                raise UserError(f"unknown parameter {key!r}; known parameters: {', '.join(self.names)}",
                                file=file, field=str(key))
        checked: dict[str, Any] = {}

        def value_of(i: int) -> Any:
            p = self._params[i]
            if p.name not in config:
                raise UserError(f"missing value for parameter {p.name!r} ({p.describe()})", file=file,
                                field=p.name)
            try:
                checked[p.name] = p.check_value(config[p.name])
            except UserError as e:
                raise UserError(e.detail, file=file, field=p.name) from None
            return checked[p.name]

        flags = self._active_flags(value_of)
        for p, a in zip(self._params, flags):
            if not a and p.name in config:
                raise UserError(f"parameter {p.name!r} is set but inactive; it is used only when "
                                f"{self._condition_text(p)}", file=file, field=p.name)
        return {p.name: checked[p.name] for p, a in zip(self._params, flags) if a}

    def default_config(self) -> dict[str, Any]:
        """Every active parameter at its default."""
        flags = self._active_flags(lambda i: self._params[i].default)
        return {p.name: p.default for p, a in zip(self._params, flags) if a}

    def encode(self, config: Mapping[str, Any]) -> np.ndarray:
        """Vector of ``config`` (validated first); NaN for inactive parameters."""
        config = self.validate(config)
        v = np.full(len(self._params), np.nan)
        for i, p in enumerate(self._params):
            if p.name in config:
                v[i] = p.to_unit(config[p.name])
        return v

    def decode(self, vector: Sequence[float] | np.ndarray) -> dict[str, Any]:
        """Configuration of ``vector``: only active parameters are present.

        Values in the dimensions of inactive parameters are ignored (they
        may hold anything, e.g. imputed values); an active parameter with
        NaN is a bug and raises ValueError.
        """
        v = np.asarray(vector, dtype=float)
        if v.shape != (len(self._params),):
            raise ValueError(f"expected a vector of length {len(self._params)}, got shape {v.shape}")

        def value_of(i: int) -> Any:
            if math.isnan(v[i]):
                raise ValueError(f"parameter {self._params[i].name!r} is active but its value is NaN")
            return self._params[i].from_unit(v[i])

        values: dict[str, Any] = {}
        flags = self._active_flags(lambda i: values.setdefault(self._params[i].name, value_of(i)))
        return {p.name: values[p.name] for p, a in zip(self._params, flags) if a}

    def canonical(self, vector: Sequence[float] | np.ndarray) -> np.ndarray:
        """``encode(decode(vector))``: rounded ints/categories, NaN when inactive."""
        return self.encode(self.decode(vector))

    def sample_vector(self, rng: np.random.Generator) -> np.ndarray:
        """A uniform draw in unit space (one ``rng.random`` call), canonical."""
        u = rng.random(len(self._params))
        card = self.cardinalities
        cat = card > 0
        u[cat] = np.minimum(np.floor(u[cat] * card[cat]), card[cat] - 1)
        return self.canonical(u)

    def sample(self, rng: np.random.Generator) -> dict[str, Any]:
        """A configuration drawn uniformly (on the log axis for log params)."""
        return self.decode(self.sample_vector(rng))

    # --- serialization
    def to_dict(self) -> dict:
        d: dict = {}
        if self.name is not None:
            d["name"] = self.name
        if self.description is not None:
            d["description"] = self.description
        d["parameters"] = {p.name: p.to_dict() for p in self._params}
        return d

    def to_yaml(self) -> str:
        return yaml.safe_dump(self.to_dict(), sort_keys=False, default_flow_style=None)

    @classmethod
    def from_dict(cls, data: Any, *, file: str | None = None) -> SearchSpace:
        """Build a space from the structure described in the module docstring."""
        if not isinstance(data, Mapping):
            raise UserError(f"expected a mapping with key 'parameters', got {type(data).__name__}", file=file)
        for key in data:
            if key not in ("name", "description", "parameters"):
                raise UserError(f"unknown key {key!r}; expected name, description, parameters", file=file,
                                field=str(key))
        for key in ("name", "description"):
            if key in data and not isinstance(data[key], str):
                raise UserError(f"expected a string, got {data[key]!r}", file=file, field=key)
        if "parameters" not in data:
            raise UserError("missing key 'parameters'", file=file)
        params_data = data["parameters"]
        if not isinstance(params_data, Mapping) or not params_data:
            raise UserError("expected a non-empty mapping from parameter names to declarations", file=file,
                            field="parameters")
        params = []
        for name, decl in params_data.items():
            where = f"parameters.{name}"
            if not isinstance(decl, Mapping):
                raise UserError(f"expected a mapping with 'type' and 'default', got {decl!r}", file=file,
                                field=where)
            kind = decl.get("type")
            if kind not in _KINDS:
                raise UserError(f"type must be one of float, int, bool, categorical, got {kind!r}", file=file,
                                field=f"{where}.type")
            for key in decl:
                if key not in _KEYS[kind]:
                    raise UserError(f"unknown key {key!r} for a {kind} parameter; expected "
                                    f"{', '.join(_KEYS[kind])}", file=file, field=where)
            required = [k for k in _KEYS[kind] if k not in ("log", "active_when")]
            for key in required:
                if key not in decl:
                    raise UserError(f"missing key {key!r}", file=file, field=where)
            cond = decl.get("active_when", {})
            if not isinstance(cond, Mapping):
                raise UserError(f"expected a mapping from parent names to lists of values, got {cond!r}",
                                file=file, field=f"{where}.active_when")
            for parent, values in cond.items():
                if not isinstance(values, list):
                    raise UserError(f"expected a list of values, got {values!r}", file=file,
                                    field=f"{where}.active_when.{parent}")
            kwargs = {k: v for k, v in decl.items() if k != "type"}
            try:
                params.append(_KINDS[kind](name, **kwargs))
            except UserError as e:
                raise UserError(e.detail, file=file, field=where) from None
        try:
            return cls(params, name=data.get("name"), description=data.get("description"))
        except UserError as e:
            raise UserError(e.detail, file=file, field=f"parameters.{e.field}" if e.field else None) from None

    @classmethod
    def from_yaml(cls, text: str, *, file: str | None = None) -> SearchSpace:
        try:
            data = parse_yaml(text)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f"line {mark.line + 1}: " if mark is not None else ""
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            raise UserError(f"{where}invalid YAML: {problem}", file=file) from None
        except UserError as e:
            raise UserError(e.detail, file=file) from None
        return cls.from_dict(data, file=file)

    @classmethod
    def load(cls, path: str | Path) -> SearchSpace:
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise UserError("no such file; expected a search space YAML file", file=str(path)) from None
        except (IsADirectoryError, PermissionError) as e:
            raise UserError(f"cannot read: {e.strerror}; expected a search space YAML file",
                            file=str(path)) from None
        return cls.from_yaml(text, file=str(path))

    # --- restriction
    def restrict(self, param_name: str, allowed_values: Iterable[Any]) -> tuple[SearchSpace, list]:
        """Keep only ``allowed_values`` of categorical ``param_name``.

        Returns ``(new_space, removed_values)`` where ``removed_values`` are
        the choices that were dropped, in declared order. Allowed values that
        the space does not list are ignored. Conditions lose the removed
        values; parameters whose condition can no longer hold disappear, and
        so do their descendants. If the default was removed, the first kept
        choice becomes the default. Keeping no choice at all is a UserError.
        """
        if param_name not in self._by_name:
            raise UserError(f"cannot restrict unknown parameter {param_name!r}; known parameters: "
                            f"{', '.join(self.names)}", field=param_name)
        target = self._by_name[param_name]
        if type(target) is not Categorical:
            raise UserError(f"cannot restrict {target.kind} parameter {param_name!r}; only categorical "
                            f"parameters can be restricted", field=param_name)
        allowed = list(allowed_values)
        kept = [c for c in target.choices if any(_same(c, a) for a in allowed)]
        removed = [c for c in target.choices if not any(_same(c, a) for a in allowed)]
        if not kept:
            raise UserError(f"none of the choices {_fmt(target.choices)} is available; available: "
                            f"{_fmt(allowed)}", field=param_name)
        default = target.default if any(_same(target.default, k) for k in kept) else kept[0]
        new_params: list[Parameter] = []
        gone: set[str] = set()
        for i in self._order:  # parents before children
            p = self._params[i]
            if any(parent in gone for parent in p.active_when):
                gone.add(p.name)
                continue
            cond = dict(p.active_when)
            if param_name in cond:
                vals = tuple(v for v in cond[param_name] if any(_same(v, k) for k in kept))
                if not vals:
                    gone.add(p.name)
                    continue
                cond[param_name] = vals
            if p.name == param_name:
                p = Categorical(p.name, kept, default, active_when=cond)
            elif cond != p.active_when:
                p = p.with_condition(cond)
            new_params.append(p)
        order = {p.name: self._index[p.name] for p in new_params}
        new_params.sort(key=lambda p: order[p.name])
        return SearchSpace(new_params, name=self.name, description=self.description), removed


def load(path: str | Path) -> SearchSpace:
    """Load a search space from a YAML file (see the module docstring)."""
    return SearchSpace.load(path)
