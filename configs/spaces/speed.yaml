# HyperPlan search space for optimizing planning speed (paper, appendix A).
# Format: see the docstring of hyperplan/optimizers/space.py. Planner names are spelled
# as OMPL spells them; parameter names are OMPL's ParamSet names, so a
# configuration can be applied with setParam(name, value). The one exception
# is `projection`, HyperPlan's own choice of projection for the planners that
# need one (it is not an OMPL parameter).
name: speed
description: Feasible planners and their main parameters (minimize planning time).
parameters:
  planner:
    type: categorical
    choices: [PRM, LazyPRM, RRT, RRTConnect, EST, BiEST, KPIECE1, BKPIECE1,
              LBKPIECE1, SBL, STRIDE]
    # The paper's baseline: the Fetch MoveIt configuration's default planner.
    default: RRTConnect
  max_nearest_neighbors:
    type: int
    low: 1
    high: 20
    # OMPL's PRM default (LazyPRM's own default is 5).
    default: 10
    active_when: {planner: [PRM, LazyPRM]}
  range:
    type: float
    low: 1
    high: 500
    # Log scale: joint-space distances of these arms are O(1) (a few radians
    # per joint), and the paper's best configurations sit both near 1
    # (range = 1.02 ... 3.81) and near 300 (range = 260 ... 401). On a linear
    # scale fewer than 1% of the samples would fall in [1, 5]; on a log scale
    # each decade gets the same share.
    log: true
    # OMPL's own default, 0, means "0.2 x the space's maximum extent", which
    # is about 2 for a 7-DOF arm; 0 is outside [1, 500], so 2 stands in.
    default: 2.0
    active_when: {planner: [LazyPRM, RRT, RRTConnect, EST, BiEST, KPIECE1, BKPIECE1,
                            LBKPIECE1, SBL, STRIDE]}
  intermediate_states:
    type: bool
    default: false          # OMPL's default for RRT and RRTConnect
    active_when: {planner: [RRT, RRTConnect]}
  goal_bias:
    type: float
    low: 0
    high: 1
    default: 0.05           # OMPL's default for RRT, KPIECE1, STRIDE (EST's own is 0.5)
    active_when: {planner: [RRT, EST, KPIECE1, STRIDE]}
  projection:
    type: categorical
    # shoulder: the first two joint angles; end_effector: the end effector
    # position computed by forward kinematics.
    choices: [shoulder, end_effector]
    default: shoulder
    active_when: {planner: [KPIECE1, BKPIECE1, LBKPIECE1, SBL, STRIDE]}
