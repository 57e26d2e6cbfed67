"""Engines: the code that actually plans. One per process (see :mod:`.base`)."""

from __future__ import annotations

from ..errors import UserError
from .base import Engine

ENGINES = ("auto", "python", "native")


def get_engine(name: str = "auto") -> Engine:
    """The engine called ``name``; ``auto`` is native when built, else python."""
    if name not in ENGINES:
        raise UserError(f"engine: expected one of {', '.join(ENGINES)}, got {name!r}")
    if name in ("native", "auto"):
        try:
            from .native import NativeEngine  # noqa: F401
        except ImportError as exc:
            if name == "native":
                raise UserError(f"engine: the native engine is not built ({exc}); "
                                "use engine: python, or see the README") from None
        else:
            return NativeEngine()
    from .python import PythonEngine
    return PythonEngine()
