# table class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: fetch-table-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.386146
  shoulder_pan_joint: -1.592237
  shoulder_lift_joint: 1.436929
  upperarm_roll_joint: -2.433428
  elbow_flex_joint: -1.978623
  forearm_roll_joint: 1.959498
  wrist_flex_joint: -0.82042
  wrist_roll_joint: -1.993426
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
