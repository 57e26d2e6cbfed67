# table class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 36); see manifest.yaml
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
  torso_lift_joint: 0.142024
  shoulder_pan_joint: 0.787156
  shoulder_lift_joint: 0.15371
  upperarm_roll_joint: 2.16174
  elbow_flex_joint: -2.072301
  forearm_roll_joint: 0.516135
  wrist_flex_joint: 1.429923
  wrist_roll_joint: -1.996836
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
