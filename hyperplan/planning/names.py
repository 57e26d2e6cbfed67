"""Every planner name some engine knows, so a misspelt name is an error, not a dropped planner.

A search space may list planners the engine at hand lacks (the ``ompl``
wheel has 14 of the native engine's 38): those are dropped with a note, so
one space serves both engines. A name that *no* engine knows (``NoSuchPlanner``,
``rrtconnect``) is a mistake in the space file: :func:`check_planner_names`
makes it an error naming the file and the field, listing the valid names and
pointing out a case-only difference.
"""

from __future__ import annotations

from typing import Iterable

from ..errors import UserError
from . import catalog as planner_catalog

#: every planner of the catalogue: OMPL 1.5.2's geometric planners as the native engine allocates them,
#: and the wheel's (2.0.1) AORRTC
KNOWN_PLANNERS = tuple(sorted(planner_catalog.names()))


def check_planner_names(names: Iterable[object], *, file: str | None, field: str) -> None:
    """A UserError for the first name in ``names`` that no engine knows."""
    by_lower = {n.lower(): n for n in KNOWN_PLANNERS}
    for name in names:
        if name in KNOWN_PLANNERS:
            continue
        hint = ""
        if isinstance(name, str) and name.lower() in by_lower:
            hint = f" (names are case-sensitive: did you mean {by_lower[name.lower()]!r}?)"
        raise UserError(f"unknown planner {name!r}{hint}; valid: {', '.join(KNOWN_PLANNERS)}",
                        file=file, field=field)
