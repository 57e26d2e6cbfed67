# HyperPlan search space for optimizing convergence to optimality (paper,
# appendix C). Format: see the docstring of hyperplan/optimizers/space.py. Planner names
# are spelled as OMPL spells them; parameter names are OMPL's ParamSet names.
name: convergence
description: Asymptotically (near-)optimal planners and their main parameters.
parameters:
  planner:
    type: categorical
    choices: [RRTstar, RRTXstatic, BITstar, AITstar, LBTRRT, SST]
    # RRT* is the classic asymptotically optimal planner (the paper names it
    # the natural baseline).
    default: RRTstar
  range:
    type: float
    low: 1
    high: 500
    # Log scale for the same reason as in speed.yaml: joint-space distances
    # are O(1), and good values are found both near 1 and in the hundreds.
    log: true
    # OMPL's default 0 means "0.2 x maximum extent", about 2 for these arms.
    default: 2.0
    active_when: {planner: [RRTstar, LBTRRT, RRTXstatic, SST]}
  goal_bias:
    type: float
    low: 0
    high: 1
    default: 0.05           # OMPL's default for all four planners
    active_when: {planner: [RRTstar, LBTRRT, RRTXstatic, SST]}
  use_k_nearest:
    type: bool
    default: true           # OMPL's default for all four planners
    active_when: {planner: [AITstar, BITstar, RRTstar, RRTXstatic]}
  samples_per_batch:
    type: int
    low: 1
    high: 10000
    log: true               # as in the paper
    default: 100            # OMPL's default for BIT* and AIT*
    active_when: {planner: [AITstar, BITstar]}
  delay_collision_checking:
    type: bool
    default: true           # OMPL's default
    active_when: {planner: [RRTstar]}
  rejection_variant:
    # One of four variants of a subroutine of RRTX: an unordered choice, so
    # it is categorical (the paper calls it categorical), with OMPL's integer
    # values. Its encoding does not pretend that variant 1 lies between 0 and 2.
    type: categorical
    choices: [0, 1, 2, 3]
    default: 0              # OMPL's default
    active_when: {planner: [RRTXstatic]}
  selection_radius:
    type: float
    low: 0.01
    high: 5
    # Log scale: the defaults (0.2, 0.1; OMPL's control-space SST's, whereas
    # OMPL 1.5.2's geometric SST starts at 5 and 3) sit near the low end of a range
    # spanning almost three decades.
    log: true
    default: 0.2            # OMPL's control-space SST's default
    active_when: {planner: [SST]}
  pruning_radius:
    type: float
    low: 0.01
    high: 5
    log: true
    default: 0.1            # OMPL's control-space SST's default
    active_when: {planner: [SST]}
