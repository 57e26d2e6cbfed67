# box class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: fetch-box-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.386143
  shoulder_pan_joint: -0.16138
  shoulder_lift_joint: -0.486897
  upperarm_roll_joint: 0.345568
  elbow_flex_joint: 0.976017
  forearm_roll_joint: -0.337366
  wrist_flex_joint: 1.130048
  wrist_roll_joint: 0.055394
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
