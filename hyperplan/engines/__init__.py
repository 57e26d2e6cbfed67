"""Engines: the code that actually plans. One per process (see :mod:`.base`).

``python`` plans with the ``ompl`` wheel and python-fcl; ``native`` with our
C++ extension over Debian's OMPL 1.5 (built when ``libompl-dev``,
``libfcl-dev``, ``liboctomap-dev`` and ``libeigen3-dev`` were installed at
build time); ``auto`` is native when the extension imports, else python.

The two engines' OMPL libraries share symbol names, so a process that loaded
one never loads the other: asking for the second is an error (``auto``
follows whichever is already loaded).
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

from ..errors import UserError

if TYPE_CHECKING:   # .base loads robots and meshes; naming the engines (ENGINES) should not
    from .base import Engine

ENGINES = ("auto", "python", "native")

_NATIVE_MODULE = "hyperplan.engines.native._native"
_WHEEL_MODULE = "ompl"


def loaded_engine() -> str | None:
    """Which engine's OMPL this process has loaded: ``native``, ``python`` or None."""
    if _NATIVE_MODULE in sys.modules:
        return "native"
    if _WHEEL_MODULE in sys.modules:
        return "python"
    return None


def get_engine(name: str = "auto") -> Engine:
    """The engine called ``name``; ``auto`` is native when built, else python."""
    if name not in ENGINES:
        raise UserError(f"engine: expected one of {', '.join(ENGINES)}, got {name!r}")
    loaded = loaded_engine()
    if name == "auto" and loaded is not None:
        name = loaded
    if loaded is not None and name != loaded:
        raise UserError(f"engine: this process already loaded the {loaded} engine's OMPL; the {name} "
                        "engine must run in a process of its own (their libompl symbols clash)")
    if name in ("native", "auto"):
        try:
            # the engines load OMPL on import: only the worker that plans imports one
            from .native import NativeEngine
        except ImportError as exc:
            if name == "native":
                raise UserError(f"engine: the native engine is not built ({exc}); "
                                "use engine: python, or see the README") from None
        else:
            return NativeEngine()
    from .python import PythonEngine  # loads the ompl wheel (see above)
    return PythonEngine()
