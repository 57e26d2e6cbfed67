"""Reading YAML files and checking their fields, with errors that name both.

Every YAML file of the project is read the same way: YAML 1.2 floats
(``5e-3`` is a number, not a string) and a duplicate key is an error.

Hostile files are bounded: aliases may add at most :data:`MAX_ALIAS_NODES`
nodes to a document once expanded (a "billion laughs" file adds ~10^9), and
an error never prints a value whole (:func:`short_repr`), since printing
expands every alias. libyaml's parser is used where PyYAML was built with it
(a 50 MB file in seconds instead of a minute).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import yaml

from .errors import UserError


#: how many nodes aliases may add to one document once expanded
MAX_ALIAS_NODES = 10_000
#: the longest value an error message shows
MAX_SHOWN = 80

# libyaml's parser when PyYAML has it; the constructor and resolver stay Python (ours below)
_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def short_repr(value: Any) -> str:
    """``repr(value)`` cut to :data:`MAX_SHOWN` characters without building the whole repr.

    Why: a value built from aliases is shared, not copied, in memory; its repr
    is not, so ``{value!r}`` of a billion-laughs value takes the machine down.
    """
    out: list[str] = []
    size = 0

    def emit(text: str) -> bool:
        """Add ``text``; False once enough is shown (the walk then stops)."""
        nonlocal size
        out.append(text)
        size += len(text)
        return size <= MAX_SHOWN

    def walk(v: Any) -> bool:
        if isinstance(v, dict):
            return (emit("{") and all((not i or emit(", ")) and walk(k) and emit(": ") and walk(x)
                                      for i, (k, x) in enumerate(v.items())) and emit("}"))
        if isinstance(v, (list, tuple)):
            return emit("[") and all((not i or emit(", ")) and walk(x) for i, x in enumerate(v)) and emit("]")
        return emit(repr(v[:MAX_SHOWN + 1]) if isinstance(v, str) else repr(v))

    walk(value)
    text = "".join(out)
    return text if len(text) <= MAX_SHOWN else text[:MAX_SHOWN] + "..."


def _expanded_size(root: yaml.Node) -> int:
    """How many nodes aliases add to ``root`` once expanded (memoized: linear in the file).

    An alias is the same node object reached twice (PyYAML's composers share
    it), so the expanded size is a sum over a graph, computed without
    recursion (a deeply nested file must not hit the recursion limit here).
    """
    sizes: dict[int, int] = {}
    on_path: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        key = id(node)
        if key in sizes:
            continue
        kids = (node.value if isinstance(node, yaml.SequenceNode)
                else [n for pair in node.value for n in pair] if isinstance(node, yaml.MappingNode) else [])
        if children_done:
            on_path.discard(key)
            sizes[key] = 1 + sum(sizes[id(c)] for c in kids)
            continue
        if key in on_path:
            raise yaml.YAMLError("recursive alias")
        on_path.add(key)
        stack.append((node, True))
        for c in kids:
            if id(c) in on_path:
                raise yaml.YAMLError("recursive alias")
            if id(c) not in sizes:
                stack.append((c, False))
    return sizes[id(root)] - len(sizes)


class _Loader(_Base):
    def get_single_data(self):
        node = self.get_single_node()
        if node is None:
            return None
        try:
            added = _expanded_size(node)
        except yaml.YAMLError:
            raise UserError("an alias refers to itself (a recursive structure); write the values out") from None
        if added > MAX_ALIAS_NODES:
            raise UserError(f"aliases (*name) expand to more than {MAX_ALIAS_NODES:,} extra values; "
                            "write the values out or use fewer aliases")
        return self.construct_document(node)


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def _construct_mapping(loader: _Loader, node: yaml.MappingNode, deep: bool = False) -> dict:
    loader.flatten_mapping(node)
    out: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in out:
            line = key_node.start_mark.line + 1
            raise UserError(f"line {line}: duplicate key {short_repr(key)}; each key may appear only once")
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def parse_yaml(text: str) -> Any:
    """``text`` as YAML (see the module docstring); a duplicate key is a :class:`UserError`."""
    loader = _Loader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise UserError("file not found", file=str(path)) from None
    except (IsADirectoryError, PermissionError) as exc:
        raise UserError(f"cannot read: {exc.strerror}", file=str(path)) from None
    try:
        return parse_yaml(text)
    except RecursionError:  # PyYAML's pure-Python constructor on a deeply nested file (libyaml stops at 1000)
        raise UserError("nested too deeply to read", file=str(path)) from None
    except UserError as exc:
        raise UserError(exc.detail, file=str(path)) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise UserError(f"not valid YAML{where}: {problem}", file=str(path)) from None


class Fields:
    """A mapping read from a file, whose accessors raise errors naming file and field."""

    def __init__(self, data: Any, file: str | Path, prefix: str = ""):
        self.file = str(file)
        self.prefix = prefix
        if not isinstance(data, dict):
            raise UserError(f"expected a mapping, got {type(data).__name__}",
                            file=self.file, field=prefix or None)
        self.data = data

    def _field(self, key: str) -> str:
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, key: str, message: str) -> UserError:
        return UserError(message, file=self.file, field=self._field(key))

    def reject_unknown(self, allowed: set[str] | list[str]) -> None:
        unknown = sorted(set(self.data) - set(allowed))
        if unknown:
            raise UserError(
                f"unknown field(s) {', '.join(map(str, unknown))}; expected one of {', '.join(sorted(allowed))}",
                file=self.file, field=self.prefix or None)

    def has(self, key: str) -> bool:
        return key in self.data and self.data[key] is not None

    def get(self, key: str, default: Any = None) -> Any:
        return self.data.get(key, default)

    def require(self, key: str) -> Any:
        if key not in self.data or self.data[key] is None:
            raise self.error(key, "missing (required)")
        return self.data[key]

    def str(self, key: str, default: Any = ..., choices: list[str] | None = None) -> str:
        value = self.require(key) if default is ... else self.data.get(key, default)
        if value is None:
            return value
        if not isinstance(value, str):
            raise self.error(key, f"expected a string, got {short_repr(value)}")
        if choices is not None and value not in choices:
            raise self.error(key, f"{short_repr(value)} is not one of {', '.join(choices)}")
        return value

    def number(self, key: str, default: Any = ..., *, low: float | None = None,
               high: float | None = None, integer: bool = False, strict_low: bool = False) -> float:
        value = self.require(key) if default is ... else self.data.get(key, default)
        if value is None:
            return value
        kind = "an integer" if integer else "a number"
        if isinstance(value, bool) or not isinstance(value, (int, float)) or (integer and not isinstance(value, int)):
            raise self.error(key, f"expected {kind}, got {short_repr(value)}")
        if not math.isfinite(value):
            # .nan compares false with every bound and .inf passes a low one: neither is a setting
            raise self.error(key, f"not a finite number ({value}); expected {kind}")
        if low is not None and (value <= low if strict_low else value < low):
            raise self.error(key, f"expected {kind} {'>' if strict_low else '>='} {low}, got {short_repr(value)}")
        if high is not None and value > high:
            raise self.error(key, f"expected {kind} <= {high}, got {short_repr(value)}")
        return value

    def bool(self, key: str, default: Any = ...) -> bool:
        value = self.require(key) if default is ... else self.data.get(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f"expected true or false, got {short_repr(value)}")
        return value

    def floats(self, key: str, length: int | None = None, default: Any = ...) -> list[float]:
        value = self.require(key) if default is ... else self.data.get(key, default)
        if value is None:
            return value
        if not isinstance(value, (list, tuple)) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            raise self.error(key, f"expected a list of numbers, got {short_repr(value)}")
        if length is not None and len(value) != length:
            raise self.error(key, f"expected {length} numbers, got {len(value)}")
        return [float(v) for v in value]

    def strings(self, key: str, default: Any = ...) -> list[str]:
        value = self.require(key) if default is ... else self.data.get(key, default)
        if value is None:
            return value
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise self.error(key, f"expected a list of strings, got {short_repr(value)}")
        return list(value)

    def sub(self, key: str, default: Any = ...) -> "Fields":
        value = self.require(key) if default is ... else self.data.get(key, default)
        return Fields(value if value is not None else {}, self.file, self._field(key))
