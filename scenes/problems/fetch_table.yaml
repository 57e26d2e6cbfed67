# Fetch, table scene at its nominal pose; goal: grasp of Can1 (offset [-0.2, 0, 0.025], quat [0, 0, 0, 1]),
# found by hyperplan.problems.ik.solve_ik (seed 0); start: home.
id: fetch-table-nominal
robot: ../../robots/fetch.yaml
scene: ../table.yaml
start: home
goal:
  torso_lift_joint: 0.185623
  shoulder_pan_joint: 0.891274
  shoulder_lift_joint: 0.659612
  upperarm_roll_joint: 1.840844
  elbow_flex_joint: -2.24006
  forearm_roll_joint: 0.631691
  wrist_flex_joint: 1.370162
  wrist_roll_joint: -1.349748
