# table class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: fetch-table-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.125453
  shoulder_pan_joint: 0.900513
  shoulder_lift_joint: -0.255568
  upperarm_roll_joint: -2.099037
  elbow_flex_joint: -2.23357
  forearm_roll_joint: 3.141592
  wrist_flex_joint: -1.75531
  wrist_roll_joint: -0.9893
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
