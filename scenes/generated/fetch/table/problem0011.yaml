# table class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: fetch-table-0011
robot: ../../../../robots/fetch.yaml
scene: scene0011.yaml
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
  torso_lift_joint: 0.306289
  shoulder_pan_joint: 0.551292
  shoulder_lift_joint: 0.379613
  upperarm_roll_joint: -2.664857
  elbow_flex_joint: -2.146011
  forearm_roll_joint: -0.681928
  wrist_flex_joint: 2.150378
  wrist_roll_joint: 2.197722
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
