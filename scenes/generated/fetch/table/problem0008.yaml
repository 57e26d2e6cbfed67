# table class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: fetch-table-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.213478
  shoulder_pan_joint: 0.669476
  shoulder_lift_joint: -0.000713
  upperarm_roll_joint: -1.137431
  elbow_flex_joint: 2.249777
  forearm_roll_joint: -2.951158
  wrist_flex_joint: 1.829545
  wrist_roll_joint: -1.916128
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
