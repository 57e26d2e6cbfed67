"""The planner catalogue: every planner HyperPlan knows, once, for both engines.

For each planner: which engines offer it, whether it takes a projection,
whether it optimizes (OMPL's ``getSpecs().optimizingPaths``), whether it
plans in several threads, and its parameters with type, default and bounds.
Everything else reads this module:

* the Python engine's registry (:func:`hyperplan.planning.registry.python_registry`):
  the entries with ``python``, each parameter with a ``wheel`` setter;
* the native engine's registry (:func:`hyperplan.engines.native.native_registry`):
  the planners the extension allocates, their parameters as OMPL's ParamSet
  names them, with the bounds and flags from here;
* the MoveIt export (which planners get a ``projection_evaluator``), the known
  planner names of a space file, and the search spaces' projection conditions
  (checked by ``tests/planning/test_planner_catalog.py``).

Where the data comes from, and how it is kept true:

* names, types and defaults are OMPL's ParamSet of the native engine's OMPL
  (Debian's 1.5.2); ``tests/planning/test_planner_catalog.py`` compares them with the
  live registry of the native engine (ParamSet names, types, defaults, range
  suggestions inside the bounds, projection and optimizing flags);
* ``wheel`` is the setter the ``ompl`` wheel (2.0.1, the Python engine) binds
  for the parameter; the same test calls every one of them on the wheel and
  reads the value back with its getter (whose value before is the default);
* bounds are HyperPlan's, from what the parameter means (a probability or a
  fraction in [0, 1], a distance at least 0, a count at least 1); both engines
  refuse a value outside them (``goal_bias: 1.5``), whereas OMPL's ParamSet
  would take it; OMPL's range suggestions are hints and stay hints;
* what the two OMPL builds do differently is in :data:`KNOWN_DIFFERENCES`
  (and docs/search-space.md); the test fails on a difference not listed there.

Importing this module imports nothing else of HyperPlan's and no OMPL.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

#: HyperPlan's own parameter of the planners that take a projection (the paper's appendix):
#: ``shoulder`` (the robot's two projection joints) or ``end_effector`` (FK position of the end effector)
PROJECTIONS = ("shoulder", "end_effector")
#: the projection of a planner that takes one when the configuration names none
DEFAULT_PROJECTION = "shoulder"

NATIVE = frozenset({"native"})
WHEEL = frozenset({"python"})
BOTH = NATIVE | WHEEL
BOOL, INT, FLOAT = "bool", "int", "float"
INF = math.inf
_ = None  # no bound


@dataclass(frozen=True)
class Param:
    name: str  # OMPL's ParamSet name
    type: str  # bool, int, float
    default: Any  # what OMPL's ParamSet reports for a planner just made
    low: float | None = None
    high: float | None = None
    #: the ompl wheel's setter; "" when the wheel binds none (the Python engine lacks the parameter)
    wheel: str = ""
    #: OMPL keeps the parameter but ignores what it is set to (its setter warns): tuning it changes nothing
    inert: bool = False


@dataclass(frozen=True)
class Entry:
    name: str
    engines: frozenset
    params: tuple[Param, ...] = ()
    projection: bool = False
    optimizing: bool = False
    multithreaded: bool = False
    #: the wheel's planner survives solve() called again on it: the Python engine reads an optimizing
    #: planner's best cost over time between slices of solve() (tests/engines/test_python.py checks
    #: each one resumes); one that does not is refused on the Python engine in convergence mode
    wheel_slices: bool = True

    def param(self, name: str) -> Param | None:
        return next((p for p in self.params if p.name == name), None)


P = Param

#: OMPL derives RRTsharp from RRTXstatic (an RRTX with threshold 0): both take these parameters
_RRTX_PARAMS = (
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('informed_sampling', BOOL, False),
        P('number_sampling_attempts', INT, 100, 1, _),
        P('range', FLOAT, 0.0, 0, _),
        P('rejection_variant', INT, 0, 0, 3),
        P('rejection_variant_alpha', FLOAT, 1.0, 0, 1),
        P('rewire_factor', FLOAT, 1.1, 0, _),
        P('sample_rejection', BOOL, False),
        P('update_children', BOOL, True),
        P('use_k_nearest', BOOL, True),
)


def _informed_rrtstar_params(ordered_sampling: bool, ordering_batch_size: int) -> tuple[Param, ...]:
    """InformedRRT*'s parameters; OMPL derives SORRT* from it, changing only these two defaults."""
    return (
        P('delay_collision_checking', BOOL, True, wheel='setDelayCC'),
        P('goal_bias', FLOAT, 0.05, 0, 1, wheel='setGoalBias'),
        P('number_sampling_attempts', INT, 100, 1, _, wheel='setNumSamplingAttempts'),
        P('ordered_sampling', BOOL, ordered_sampling, wheel='setOrderedSampling'),
        P('ordering_batch_size', INT, ordering_batch_size, 1, _, wheel='setBatchSize'),
        P('prune_threshold', FLOAT, 0.05, 0, 1, wheel='setPruneThreshold'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
        P('rewire_factor', FLOAT, 1.1, 0, _, wheel='setRewireFactor'),
        P('use_k_nearest', BOOL, True, wheel='setKNearest'),
    )


CATALOG = (
    Entry('ABITstar', NATIVE, optimizing=True, params=(
        P('delay_rewiring_to_first_solution', BOOL, False, inert=True),
        P('drop_unconnected_samples_on_prune', BOOL, False),
        P('find_approximate_solutions', BOOL, False),
        P('inflation_scaling_parameter', FLOAT, 10.0, 1, _),
        P('initial_inflation_factor', FLOAT, 1000000.0, 1, _),
        P('prune_threshold_as_fractional_cost_change', FLOAT, 0.05, 0, 1),
        P('rewire_factor', FLOAT, 1.1, 0, _),
        P('samples_per_batch', INT, 100, 1, _),
        P('stop_on_each_solution_improvement', BOOL, False),
        P('truncation_scaling_parameter', FLOAT, 5.0, 1, _),
        P('use_graph_pruning', BOOL, True),
        P('use_just_in_time_sampling', BOOL, False, inert=True),
        P('use_k_nearest', BOOL, True),
        P('use_strict_queue_ordering', BOOL, True, inert=True),
    )),
    Entry('AITstar', NATIVE, optimizing=True, params=(
        P('find_approximate_solutions', BOOL, True),
        P('rewire_factor', FLOAT, 1.0, 0, _),
        P('samples_per_batch', INT, 100, 1, _),
        P('use_graph_pruning', BOOL, True),
        P('use_k_nearest', BOOL, True),
    )),
    Entry('AnytimePathShortening', NATIVE, optimizing=True, multithreaded=True, params=(
        P('hybridize', BOOL, True),
        P('max_hybrid_paths', INT, 24, 0, _),
        P('num_planners', INT, 2, 0, _),  # 0: one per hardware thread
        P('shortcut', BOOL, True),
    )),
    Entry('AORRTC', WHEEL, optimizing=True, wheel_slices=False, params=(
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('BFMT', BOTH, params=(
        P('balanced', BOOL, False),
        P('cache_cc', BOOL, True, wheel='setCacheCC'),
        P('extended_fmt', BOOL, True, wheel='setExtendedFMT'),
        P('heuristics', BOOL, True, wheel='setHeuristics'),
        P('nearest_k', BOOL, True, wheel='setNearestK'),
        P('num_samples', INT, 1000, 1, _, wheel='setNumSamples'),
        P('optimality', BOOL, True),
        P('radius_multiplier', FLOAT, 1.0, 0, _, wheel='setRadiusMultiplier'),
    )),
    Entry('BiEST', NATIVE, params=(
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('BiRLRT', NATIVE, params=(
        P('keep_last_valid', BOOL, False),
        P('max_dist_near', FLOAT, 0.0, 0, _),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('BiTRRT', NATIVE, params=(
        P('cost_threshold', FLOAT, INF),
        P('frontier_node_ratio', FLOAT, 0.1, 0, 1),
        P('frontier_threshold', FLOAT, 0.0, 0, _),
        P('init_temperature', FLOAT, 100.0, 0, _),
        P('range', FLOAT, 0.0, 0, _),
        P('temp_change_factor', FLOAT, 0.1, 0, _),
    )),
    Entry('BITstar', BOTH, optimizing=True, params=(
        P('delay_rewiring_to_first_solution', BOOL, False, wheel='setDelayRewiringUntilInitialSolution', inert=True),
        P('drop_unconnected_samples_on_prune', BOOL, False, wheel='setDropSamplesOnPrune'),
        P('find_approximate_solutions', BOOL, False, wheel='setConsiderApproximateSolutions'),
        P('prune_threshold_as_fractional_cost_change', FLOAT, 0.05, 0, 1, wheel='setPruneThresholdFraction'),
        P('rewire_factor', FLOAT, 1.1, 0, _, wheel='setRewireFactor'),
        P('samples_per_batch', INT, 100, 1, _, wheel='setSamplesPerBatch'),
        P('stop_on_each_solution_improvement', BOOL, False, wheel='setStopOnSolnImprovement'),
        P('use_graph_pruning', BOOL, True, wheel='setPruning'),
        P('use_just_in_time_sampling', BOOL, False, wheel='setJustInTimeSampling', inert=True),
        P('use_k_nearest', BOOL, True, wheel='setUseKNearest'),
        P('use_strict_queue_ordering', BOOL, True, wheel='setStrictQueueOrdering', inert=True),
    )),
    Entry('BKPIECE1', BOTH, projection=True, params=(
        P('border_fraction', FLOAT, 0.9, 0, 1, wheel='setBorderFraction'),
        P('failed_expansion_score_factor', FLOAT, 0.5, 0, 1, wheel='setFailedExpansionCellScoreFactor'),
        P('min_valid_path_fraction', FLOAT, 0.5, 0, 1, wheel='setMinValidPathFraction'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('CForest', NATIVE, optimizing=True, multithreaded=True, params=(
        P('focus_search', BOOL, True),
        P('num_threads', INT, 2, 0, _),  # 0: one per hardware thread
    )),
    Entry('EST', NATIVE, params=(
        P('goal_bias', FLOAT, 0.5, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('FMT', BOTH, params=(
        P('cache_cc', BOOL, True, wheel='setCacheCC'),
        P('extended_fmt', BOOL, True, wheel='setExtendedFMT'),
        P('heuristics', BOOL, False, wheel='setHeuristics'),
        P('num_samples', INT, 1000, 1, _, wheel='setNumSamples'),
        P('radius_multiplier', FLOAT, 1.1, 0, _, wheel='setRadiusMultiplier'),
        P('use_k_nearest', BOOL, True, wheel='setNearestK'),
    )),
    Entry('InformedRRTstar', BOTH, optimizing=True, params=_informed_rrtstar_params(False, 1)),
    Entry('KPIECE1', BOTH, projection=True, params=(
        P('border_fraction', FLOAT, 0.9, 0, 1, wheel='setBorderFraction'),
        P('failed_expansion_score_factor', FLOAT, 0.5, 0, 1, wheel='setFailedExpansionCellScoreFactor'),
        P('goal_bias', FLOAT, 0.05, 0, 1, wheel='setGoalBias'),
        P('min_valid_path_fraction', FLOAT, 0.2, 0, 1, wheel='setMinValidPathFraction'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('LazyPRM', NATIVE, optimizing=True, params=(
        P('max_nearest_neighbors', INT, 0, 1, _),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('LazyPRMstar', NATIVE, optimizing=True, params=()),
    Entry('LazyRRT', NATIVE, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('LBKPIECE1', BOTH, projection=True, params=(
        P('border_fraction', FLOAT, 0.9, 0, 1, wheel='setBorderFraction'),
        P('min_valid_path_fraction', FLOAT, 0.5, 0, 1, wheel='setMinValidPathFraction'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('LBTRRT', NATIVE, params=(
        P('epsilon', FLOAT, 0.4, 0, _),
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('PDST', NATIVE, projection=True, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
    )),
    Entry('PRM', BOTH, optimizing=True, multithreaded=True, params=(
        P('max_nearest_neighbors', INT, 0, 1, _, wheel='setMaxNearestNeighbors'),
    )),
    Entry('PRMstar', BOTH, optimizing=True, multithreaded=True, params=()),
    Entry('ProjEST', NATIVE, projection=True, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('pRRT', NATIVE, multithreaded=True, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
        P('thread_count', INT, 2, 1, _),
    )),
    Entry('pSBL', NATIVE, projection=True, multithreaded=True, params=(
        P('range', FLOAT, 0.0, 0, _),
        P('thread_count', INT, 2, 1, _),
    )),
    Entry('RLRT', NATIVE, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('keep_last_valid', BOOL, False),
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('RRT', BOTH, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1, wheel='setGoalBias'),
        P('intermediate_states', BOOL, False, wheel='setIntermediateStates'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('RRTConnect', BOTH, params=(
        P('intermediate_states', BOOL, False, wheel='setIntermediateStates'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
    )),
    Entry('RRTsharp', NATIVE, optimizing=True, params=_RRTX_PARAMS),
    Entry('RRTstar', BOTH, optimizing=True, params=(
        P('delay_collision_checking', BOOL, True, wheel='setDelayCC'),
        P('focus_search', BOOL, False, wheel='setFocusSearch'),
        P('goal_bias', FLOAT, 0.05, 0, 1, wheel='setGoalBias'),
        P('informed_sampling', BOOL, False, wheel='setInformedSampling'),
        P('new_state_rejection', BOOL, False, wheel='setNewStateRejection'),
        P('number_sampling_attempts', INT, 100, 1, _, wheel='setNumSamplingAttempts'),
        P('ordered_sampling', BOOL, False, wheel='setOrderedSampling'),
        P('ordering_batch_size', INT, 1, 1, _, wheel='setBatchSize'),
        P('prune_threshold', FLOAT, 0.05, 0, 1, wheel='setPruneThreshold'),
        P('pruned_measure', BOOL, False, wheel='setPrunedMeasure'),
        P('range', FLOAT, 0.0, 0, _, wheel='setRange'),
        P('rewire_factor', FLOAT, 1.1, 0, _, wheel='setRewireFactor'),
        P('sample_rejection', BOOL, False, wheel='setSampleRejection'),
        P('tree_pruning', BOOL, False, wheel='setTreePruning'),
        P('use_admissible_heuristic', BOOL, True, wheel='setAdmissibleCostToCome'),
        P('use_k_nearest', BOOL, True, wheel='setKNearest'),
    )),
    Entry('RRTXstatic', NATIVE, optimizing=True, params=(P('epsilon', FLOAT, 0.0, 0, _),) + _RRTX_PARAMS),
    Entry('SBL', NATIVE, projection=True, params=(
        P('range', FLOAT, 0.0, 0, _),
    )),
    Entry('SORRTstar', BOTH, optimizing=True, params=_informed_rrtstar_params(True, 100)),
    Entry('SPARS', NATIVE, optimizing=True, multithreaded=True, params=(
        P('dense_delta_fraction', FLOAT, 0.001, 0, 1),
        P('max_failures', INT, 1000, 1, _),
        P('sparse_delta_fraction', FLOAT, 0.25, 0, 1),
        P('stretch_factor', FLOAT, 3.0, 1, _),
    )),
    Entry('SPARStwo', NATIVE, optimizing=True, multithreaded=True, params=(
        P('dense_delta_fraction', FLOAT, 0.001, 0, 1),
        P('max_failures', INT, 5000, 1, _),
        P('sparse_delta_fraction', FLOAT, 0.25, 0, 1),
        P('stretch_factor', FLOAT, 3.0, 1, _),
    )),
    Entry('SST', NATIVE, params=(
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('pruning_radius', FLOAT, 3.0, 0, _),
        P('range', FLOAT, 5.0, 0, _),
        P('selection_radius', FLOAT, 5.0, 0, _),
    )),
    Entry('STRIDE', NATIVE, projection=True, params=(
        P('degree', INT, 16, 1, _),
        P('estimated_dimension', FLOAT, 2.0, 1, _),
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('max_degree', INT, 18, 1, _),
        P('max_pts_per_leaf', INT, 6, 1, _),
        P('min_degree', INT, 12, 1, _),
        P('min_valid_path_fraction', FLOAT, 0.2, 0, 1),
        P('range', FLOAT, 0.0, 0, _),
        P('use_projected_distance', BOOL, False),
    )),
    Entry('TRRT', NATIVE, params=(
        P('cost_threshold', FLOAT, INF),
        P('frontier_node_ratio', FLOAT, 0.1, 0, 1),
        P('frontier_threshold', FLOAT, 0.0, 0, _),
        P('goal_bias', FLOAT, 0.05, 0, 1),
        P('init_temperature', FLOAT, 100.0, 0, _),
        P('range', FLOAT, 0.0, 0, _),
        P('temp_change_factor', FLOAT, 0.1, 0, _),
    )),
)

#: (planner, parameter or "", what): where the native engine's OMPL 1.5.2 and the wheel's 2.0.1 differ,
#: and the defaults outside their bounds. tests/planning/test_planner_catalog.py fails on a difference in a
#: default or a setter, or a default outside its bounds, that is not here.
KNOWN_DIFFERENCES = (
    ("", "", "the wheel binds 13 of OMPL 1.5.2's planners (and AORRTC, which 1.5.2 lacks): the other 25 "
             "are native only, and a space's planners an engine lacks are dropped with a warning"),
    ("", "", "the wheel cannot return getSpecs() or params(): the Python engine takes the optimizing and "
             "multithreaded flags from this catalogue, as OMPL 1.5.2 reports them"),
    ("AORRTC", "", "OMPL 2.0's planner, on the Python engine only; the wheel's crashes (segmentation "
                   "fault) when solve() is called on it again, so its best cost over time cannot be read: "
                   "refused in convergence mode"),
    ("BFMT", "balanced", "the wheel binds no setter: native only"),
    ("BFMT", "optimality", "the wheel binds no setter: native only"),
    ("PRM", "max_nearest_neighbors", "reads 0 until setup, which then connects 10 neighbours; a value "
                                      "set must be at least 1"),
    ("LazyPRM", "max_nearest_neighbors", "reads 0 until setup, which then connects 5 neighbours; a value "
                                          "set must be at least 1"),
)


def names() -> tuple[str, ...]:
    """Every planner some engine offers."""
    return tuple(e.name for e in CATALOG)


_BY_NAME = {e.name: e for e in CATALOG}


def entry(name: str) -> Entry | None:
    """The catalogue's entry of a planner, None for a name it does not know."""
    return _BY_NAME.get(name)


def on_engine(engine: str) -> tuple[Entry, ...]:
    """The planners the catalogue says ``engine`` (``native`` or ``python``) offers."""
    return tuple(e for e in CATALOG if engine in e.engines)


def projection_planners() -> frozenset[str]:
    """The planners that take a projection (``projection: shoulder | end_effector``)."""
    return frozenset(e.name for e in CATALOG if e.projection)


def slices_on_wheel(name: str) -> bool:
    """Whether the Python engine can read ``name``'s best cost over time (see :attr:`Entry.wheel_slices`)."""
    known = entry(name)
    return known is None or known.wheel_slices


def application_order(params: dict[str, Any]) -> list[tuple[str, Any]]:
    """The order both engines set parameters in, before the planner's setup and again after it.

    Some setters depend on others: LazyPRM's max_nearest_neighbors builds its
    connection strategy from the range as it is at that moment (0 before
    setup: no edges at all), and setting range afterwards resets it. So range
    goes first; setting every value again after setup undoes what setup chose
    over them.
    """
    return sorted(((k, v) for k, v in params.items() if k != "projection"), key=lambda kv: kv[0] != "range")
