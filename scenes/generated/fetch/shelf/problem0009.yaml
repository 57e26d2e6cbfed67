# shelf class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
id: fetch-shelf-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.000131
  shoulder_pan_joint: 0.168433
  shoulder_lift_joint: -0.217102
  upperarm_roll_joint: 1.897917
  elbow_flex_joint: 1.589837
  forearm_roll_joint: -2.249962
  wrist_flex_joint: 0.489975
  wrist_roll_joint: 0.852749
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
