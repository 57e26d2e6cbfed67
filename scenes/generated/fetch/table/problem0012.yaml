# table class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: fetch-table-0012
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
  torso_lift_joint: 0.381782
  shoulder_pan_joint: 0.752086
  shoulder_lift_joint: 0.344888
  upperarm_roll_joint: -0.017799
  elbow_flex_joint: 1.629982
  forearm_roll_joint: -2.846829
  wrist_flex_joint: 1.954682
  wrist_roll_joint: -3.010976
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
