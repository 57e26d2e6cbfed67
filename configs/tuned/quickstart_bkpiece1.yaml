# The configuration `hyperplan optimize configs/quickstart.yaml` ends with on the
# native engine (tuned for L_q on three Fetch Shelf instances); used by the
# benchmark against default RRTConnect (docs/results/benchmark-mbm-fetch.md).
planner: BKPIECE1
params: {range: 1.29, projection: end_effector}
