# fetch, shelf scene; goal: grasp of Can1 (offset [-0.2, 0, 0.05], quat [0, 0, 0, 1]),
# found by hyperplan.problems.ik.solve_ik (seed 0); start: home.
id: fetch_shelf
robot: ../../robots/fetch.yaml
scene: ../shelf.yaml
start: home
goal:
  torso_lift_joint: 0.011633
  shoulder_pan_joint: 1.006855
  shoulder_lift_joint: -1.062733
  upperarm_roll_joint: -1.870561
  elbow_flex_joint: 1.646468
  forearm_roll_joint: 1.989848
  wrist_flex_joint: 0.865858
  wrist_roll_joint: -1.469269
