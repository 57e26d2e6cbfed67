"""The native engine: our C++ extension over Debian's OMPL 1.5, FCL 0.7 and OctoMap.

Importing this package raises :class:`ImportError` when the extension was not
built (the package's build skips it when the system libraries are missing),
which is how :func:`hyperplan.engines.get_engine` decides ``auto``.

Never import the ``ompl`` wheel (the Python engine) in a process that loaded
this module: the two libompl builds share symbol names.
"""

from __future__ import annotations

try:
    from . import _native  # noqa: F401
except ImportError as exc:  # not built: the build found no OMPL/FCL/OctoMap, or a pure-Python install
    raise ImportError("the extension hyperplan.engines.native._native is not built (install libompl-dev "
                      "libfcl-dev liboctomap-dev libeigen3-dev, then reinstall the package): "
                      f"{exc}") from exc
from .engine import NativeEngine, native_registry, robot_arrays

__all__ = ["NativeEngine", "native_registry", "robot_arrays"]
