# table class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
id: fetch-table-0005
robot: ../../../../robots/fetch.yaml
scene: scene0005.yaml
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
  torso_lift_joint: 0.376962
  shoulder_pan_joint: 0.590113
  shoulder_lift_joint: 1.094389
  upperarm_roll_joint: 1.418253
  elbow_flex_joint: 1.412026
  forearm_roll_joint: -1.300009
  wrist_flex_joint: -0.79584
  wrist_roll_joint: -1.273475
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
