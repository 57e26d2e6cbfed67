"""A planning job: what a worker is asked to do (one planner configuration on some problems)."""

from __future__ import annotations

import math

from dataclasses import asdict, dataclass, field
from typing import Any

from .. import constants
from ..errors import UserError

MODES = ("speed", "convergence")
REPRESENTATIONS = ("mesh", "octomap")
#: the robot's collision model: its meshes (exact), spheres covering them (native engine), or
#: VAMP's spheres and SIMD checks (native engine, VAMP's four robots; not conservative: docs/vamp.md)
COLLISION_MODELS = ("mesh", "spheres", "vamp")
#: voxel size (m) of a scene turned into an OctoMap
DEFAULT_OCTOMAP_RESOLUTION = constants.OCTOMAP_RESOLUTION
#: OMPL's longest valid segment fraction (MoveIt's longest_valid_segment_fraction) by default
DEFAULT_SEGMENT_FRACTION = constants.SEGMENT_FRACTION
#: with ``check_rate``: how many times its budget a run may take in wall time before it is stopped anyway
DETERMINISTIC_SLACK = 10.0


@dataclass
class PlanningJob:
    """One configuration, one budget, some problems.

    ``budget`` is the time t (seconds) per problem. In mode ``speed`` the
    worker re-plans until t is used and the cut-off run is kept last (see
    :mod:`hyperplan.planning.records`); in mode ``convergence`` it makes ``runs``
    runs of t/runs seconds. ``max_runs`` bounds re-planning on trivial
    problems. ``simplify`` turns on path simplification (needed for D_q);
    its time counts against the budget, as a robot would wait for it.
    ``seed`` is the run's seed: every planning run is seeded from (seed, id,
    problem, run index), see :mod:`hyperplan.planning.seeding`.
    Unknown fields in :meth:`from_dict` are errors.

    ``paths`` asks the worker to send each solved run's waypoints along with
    its record (they are large, so only when a caller uses them);
    ``validate_paths`` re-validates every exact solution with the other
    engine's checker at ``validation_factor`` times the motion validator's
    resolution (:mod:`hyperplan.planning.validation`) and turns an invalid one into
    status ``invalid_path``. Validation time is not planning time: it does
    not count against the budget, and extends the job's wall limit.

    ``vamp_padding``, ``vamp_self_check`` and ``vamp_lazy`` shape ``collision: vamp``
    (:class:`hyperplan.engines.vamp.VampOptions`); other models ignore them.

    ``check_rate`` (``--deterministic``): validity checks per second. A run
    then ends after ``t * check_rate`` checks (simplification after
    ``simplify_time * check_rate`` more) and its time is its checks divided
    by the rate, so the same job gives the same records on any machine and
    under any load; wall time only bounds it as a safety net,
    :data:`DETERMINISTIC_SLACK` times longer. None: wall-clock time.
    """

    problems: list[str]
    planner: str
    params: dict[str, Any] = field(default_factory=dict)
    budget: float = 1.0
    mode: str = "speed"
    runs: int = constants.M
    max_runs: int = 1000
    representation: str = "mesh"
    octomap_resolution: float = DEFAULT_OCTOMAP_RESOLUTION
    collision: str = "mesh"
    simplify: bool = False
    simplify_time: float = 1.0
    segment_fraction: float = DEFAULT_SEGMENT_FRACTION
    paths: bool = False
    validate_paths: bool = False
    validation_factor: float = constants.VALIDATION_FACTOR
    vamp_padding: float = constants.VAMP_PADDING
    vamp_self_check: bool | list[str] = constants.VAMP_SELF_CHECK
    vamp_lazy: bool = constants.VAMP_LAZY
    id: str = ""
    seed: int = 0
    check_rate: float | None = None

    def __post_init__(self):
        if self.mode not in MODES:
            raise UserError(f"mode: expected one of {', '.join(MODES)}, got {self.mode!r}")
        if self.representation not in REPRESENTATIONS:
            raise UserError(f"representation: expected one of {', '.join(REPRESENTATIONS)}, "
                            f"got {self.representation!r}")
        if self.collision not in COLLISION_MODELS:
            raise UserError(f"collision: expected one of {', '.join(COLLISION_MODELS)}, got {self.collision!r}")
        if not (self.budget > 0):
            raise UserError(f"budget: expected a positive number of seconds, got {self.budget!r}")
        if self.runs < 1 or self.max_runs < 1:
            raise UserError("runs and max_runs must be at least 1")
        if not self.problems:
            raise UserError("a job needs at least one problem")
        if self.check_rate is not None and not (self.check_rate > 0 and math.isfinite(self.check_rate)):
            raise UserError(f"check_rate: expected a positive number of checks per second, got {self.check_rate!r}")
        if not (0 <= self.vamp_padding <= 0.5):
            raise UserError(f"vamp_padding: expected metres from 0 to 0.5, got {self.vamp_padding!r}")
        if not (self.validation_factor >= 1):
            raise UserError(f"validation_factor: expected a number >= 1, got {self.validation_factor!r}")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "PlanningJob":
        known = set(cls.__dataclass_fields__)
        unknown = sorted(set(data) - known)
        if unknown:
            raise UserError(f"unknown job field(s) {', '.join(unknown)}")
        return cls(**data)

    def wall_limit(self, grace: float = 5.0) -> float:
        """Seconds after which a worker still on this job is killed (planning + simplification + slack)."""
        per_problem = self.budget + (self.simplify_time if self.simplify else 0.0)
        slack = DETERMINISTIC_SLACK if self.check_rate else 1.0
        return len(self.problems) * per_problem * 1.2 * slack + grace
