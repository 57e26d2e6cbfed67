# table class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 18); see manifest.yaml
id: fetch-table-0007
robot: ../../../../robots/fetch.yaml
scene: scene0007.yaml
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
  torso_lift_joint: 0.015348
  shoulder_pan_joint: -1.185392
  shoulder_lift_joint: -0.143545
  upperarm_roll_joint: -1.627668
  elbow_flex_joint: -2.071994
  forearm_roll_joint: 0.042335
  wrist_flex_joint: 1.124328
  wrist_roll_joint: 1.702075
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
