# table class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 10); see manifest.yaml
id: fetch-table-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  torso_lift_joint: 0.0
  shoulder_pan_joint: -0.822347
  shoulder_lift_joint: -0.987545
  upperarm_roll_joint: -1.091482
  elbow_flex_joint: 2.245414
  forearm_roll_joint: -0.319355
  wrist_flex_joint: -1.158415
  wrist_roll_joint: 0.667229
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
