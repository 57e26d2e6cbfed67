# Fetch, box scene at its nominal pose; goal: grasp of Can1 (offset [0, 0, 0.25], quat [0, 0.707, 0, 0.707]),
# found by hyperplan.problems.ik.solve_ik (seed 0); start: home.
id: fetch-box-nominal
robot: ../../robots/fetch.yaml
scene: ../box.yaml
start: home
goal:
  torso_lift_joint: 0.333572
  shoulder_pan_joint: -0.062191
  shoulder_lift_joint: -0.221071
  upperarm_roll_joint: 0.296445
  elbow_flex_joint: 0.533412
  forearm_roll_joint: 2.839133
  wrist_flex_joint: -1.279232
  wrist_roll_joint: -3.047583
