# box class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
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
  torso_lift_joint: 0.375467
  shoulder_pan_joint: -0.13349
  shoulder_lift_joint: -0.197415
  upperarm_roll_joint: 2.577082
  elbow_flex_joint: -0.996806
  forearm_roll_joint: -2.43451
  wrist_flex_joint: 0.939874
  wrist_roll_joint: -0.227446
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
