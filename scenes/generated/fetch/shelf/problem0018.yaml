# shelf class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 52); see manifest.yaml
id: fetch-shelf-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
start:
  torso_lift_joint: 0.1
  shoulder_pan_joint: 1.32
  shoulder_lift_joint: 1.4
  upperarm_roll_joint: -0.2
  elbow_flex_joint: 1.72
  forearm_roll_joint: 0.0
  wrist_flex_joint: 1.66
  wrist_roll_joint: 0.0
goal:
  torso_lift_joint: 0.385592
  shoulder_pan_joint: -0.23969
  shoulder_lift_joint: 1.159179
  upperarm_roll_joint: -2.47953
  elbow_flex_joint: 1.768085
  forearm_roll_joint: -0.507066
  wrist_flex_joint: -0.521626
  wrist_roll_joint: -2.949028
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
