# table class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: fetch-table-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.306209
  shoulder_pan_joint: 0.551217
  shoulder_lift_joint: 0.379512
  upperarm_roll_joint: -2.664719
  elbow_flex_joint: -2.146242
  forearm_roll_joint: -0.681971
  wrist_flex_joint: 2.15037
  wrist_roll_joint: 2.197502
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
