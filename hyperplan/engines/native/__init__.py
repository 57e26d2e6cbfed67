"""The native engine: our C++ extension over Debian's OMPL 1.5, FCL 0.7 and OctoMap.

Importing this package raises :class:`ImportError` when the extension was not
built (the package's build skips it when the system libraries are missing),
which is how :func:`hyperplan.engines.get_engine` decides ``auto``.

Never import the ``ompl`` wheel (the Python engine) in a process that loaded
this module: the two libompl builds share symbol names.
"""

from __future__ import annotations

from . import _native  # noqa: F401 - ImportError here means "not built"
from .engine import NativeEngine, NativePrepared, native_registry, robot_arrays

__all__ = ["NativeEngine", "NativePrepared", "native_registry", "robot_arrays"]
