"""Comparing run configs: the fingerprint of their parts, and readable differences."""

from __future__ import annotations

import hashlib
import json
from numbers import Real
from typing import Any, Mapping, Sequence

#: what :func:`lookup` returns for a path that is not there
MISSING = object()


def lookup(config: Any, dotted: str) -> Any:
    """The value at the dotted path ``dotted`` of nested mappings, or :data:`MISSING`."""
    node = config
    for part in dotted.split("."):
        if not isinstance(node, Mapping) or part not in node:
            return MISSING
        node = node[part]
    return node


def fingerprint_of(config: Mapping[str, Any], keys: Sequence[str] | None) -> str:
    """sha256 of the canonical JSON of the ``keys`` (dotted paths) of ``config``
    (the whole config when ``keys`` is None)."""
    if keys is None:
        part: Any = config
    else:
        part = {k: v for k in keys if (v := lookup(config, k)) is not MISSING}
    text = json.dumps(part, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def _fmt(value: Any) -> str:
    if value is MISSING:
        return "absent"
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def diff_configs(stored: Any, now: Any, prefix: str = "") -> list[str]:
    """Readable key-by-key differences of two nested dicts:
    ``["loss.name: 'L_q' (stored) vs 'D_q' (now)", ...]``."""
    if isinstance(stored, Mapping) and isinstance(now, Mapping):
        out: list[str] = []
        keys = list(stored) + [k for k in now if k not in stored]
        for k in keys:
            name = f"{prefix}.{k}" if prefix else str(k)
            out += diff_configs(stored.get(k, MISSING), now.get(k, MISSING), name)
        return out
    if stored is MISSING and now is MISSING:
        return []
    if stored is not MISSING and now is not MISSING and type(stored) is type(now) \
            and stored == now:
        return []
    if isinstance(stored, Real) and isinstance(now, Real) and not isinstance(stored, bool) \
            and not isinstance(now, bool) and stored == now:
        return []   # 1 vs 1.0
    return [f"{prefix or '(config)'}: {_fmt(stored)} (stored) vs {_fmt(now)} (now)"]
