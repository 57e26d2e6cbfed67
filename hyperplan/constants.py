"""The defaults more than one module needs, each defined here once.

Modules import these (some keep their older names for them, e.g.
``job.DEFAULT_OCTOMAP_RESOLUTION``, ``tables.NA_THRESHOLD``); the native
engine gets the segment fraction and the projection's cells with each job, never its own copy.
``tests/test_constants.py`` checks that no other module of ``hyperplan/``
assigns these values itself.
"""

#: longest valid segment, as a fraction of the state space's extent (OMPL's
#: ``setLongestValidSegmentFraction``): OMPL's and MoveIt's default, and what
#: MotionBenchMaker's tuned Fetch configurations used, so our losses are measured at
#: the collision-check resolution a MoveIt user plans with
SEGMENT_FRACTION = 0.005

#: voxel size (m) of a scene turned into an OctoMap: 2 cm, the cell size of a typical
#: perception pipeline's map at arm's length; it inflates obstacles by at most one
#: cell (docs/octomap.md), about the paper's "slightly inflates"
OCTOMAP_RESOLUTION = 0.02

#: cells per joint range along each axis of the shoulder projection (the grid KPIECE, SBL, ProjEST
#: and the other projection planners discretize by): 20 is what OMPL itself splits each axis into
#: when it infers a projection's cell sizes (magic::PROJECTION_DIMENSION_SPLITS, used for the
#: end-effector projection), so both projections grid alike. Both engines read it from here; the
#: native one gets it with each job, as it gets the segment fraction
PROJECTION_CELLS = 20

#: losses above this print as N/A in Table I: the paper's threshold ("such a test case
#: timed out"), kept so our tables compare cell by cell
NA_THRESHOLD = 600.0

#: quantile of L_q, D_q and C_q: the paper's experiments and the 2021 code, between the
#: median (q = 0.5) and the worst case (docs/losses.md)
Q = 0.7

#: l_max per loss, the stand-in for a path that is not there (docs/losses.md): D_q 100 s of trajectory,
#: far above any arm motion yet not swamping a mean over problems; L_q 100 on the same scale, where it
#: only replaces d² when no run made any path; C_q 1e5, the 2021 code's constant, above any path cost
L_MAX = {"L_q": 100.0, "D_q": 100.0, "C_q": 1e5}

#: runs per problem of the convergence loss C_q (and a job's ``runs`` otherwise): the
#: paper's and the 2021 code's value (docs/losses.md)
M = 10

#: re-validation of solution paths checks this many times finer than the motion
#: validator: docs/results/path-validation.md found nearly everything 10x finds
#: already at 2x to 5x, so 10x is a margin, still cheap next to planning
VALIDATION_FACTOR = 10.0
#: paths planned with collision: vamp are re-validated at the motion validator's own resolution
#: (factor 1): the check a path planned on meshes gets, so VAMP's word is replaced by the meshes'
VAMP_VALIDATION_FACTOR = 1.0

#: collision: vamp: metres every obstacle grows by before VAMP checks it (VAMP's spheres sit a few
#: millimetres inside the meshes). docs/results/vamp.md measured 5 and 10 mm: 10 mm leaves fewer
#: rejected paths but closes narrow passages (MotionBenchMaker's narrow, shelf and tall sets)
VAMP_PADDING = 0.005
#: collision: vamp: check every self-collision pair again with our sphere model, confirmed on the meshes
VAMP_SELF_CHECK = True
#: collision: vamp: the self check is lazy: a run that stops at its first solution plans with VAMP
#: alone, checks the solution path, and plans again with the self check on every state only when the
#: path self-collides (docs/vamp.md, "The lazy self check")
VAMP_LAZY = True
