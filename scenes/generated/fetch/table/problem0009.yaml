# table class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
id: fetch-table-0009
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
  torso_lift_joint: 0.151232
  shoulder_pan_joint: -0.08858
  shoulder_lift_joint: 0.937806
  upperarm_roll_joint: 1.161442
  elbow_flex_joint: 2.236499
  forearm_roll_joint: 2.344554
  wrist_flex_joint: 1.106659
  wrist_roll_joint: 1.213456
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
