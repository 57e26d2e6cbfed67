# box class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: fetch-box-0011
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
  torso_lift_joint: 0.247148
  shoulder_pan_joint: 0.497454
  shoulder_lift_joint: -1.0e-06
  upperarm_roll_joint: 1.969198
  elbow_flex_joint: 1.0e-06
  forearm_roll_joint: -1.969198
  wrist_flex_joint: 1.560954
  wrist_roll_joint: 0.012127
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
