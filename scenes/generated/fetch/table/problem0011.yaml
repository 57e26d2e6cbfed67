# table class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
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
  torso_lift_joint: 0.151093
  shoulder_pan_joint: -0.089801
  shoulder_lift_joint: 0.940803
  upperarm_roll_joint: 1.162821
  elbow_flex_joint: 2.236412
  forearm_roll_joint: 2.345096
  wrist_flex_joint: 1.104298
  wrist_roll_joint: 1.21018
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
