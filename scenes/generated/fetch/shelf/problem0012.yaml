# shelf class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: fetch-shelf-0012
robot: ../../../../robots/fetch.yaml
scene: scene0012.yaml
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
  torso_lift_joint: 0.108151
  shoulder_pan_joint: 1.054976
  shoulder_lift_joint: -0.685179
  upperarm_roll_joint: -2.297941
  elbow_flex_joint: 0.844195
  forearm_roll_joint: -1.791473
  wrist_flex_joint: -0.935865
  wrist_roll_joint: 3.140344
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
