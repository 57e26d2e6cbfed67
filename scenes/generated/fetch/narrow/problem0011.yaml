# narrow class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
id: fetch-narrow-0011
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
  torso_lift_joint: 0.375781
  shoulder_pan_joint: -0.239527
  shoulder_lift_joint: 0.887099
  upperarm_roll_joint: -0.128957
  elbow_flex_joint: -1.21215
  forearm_roll_joint: 2.25629
  wrist_flex_joint: -0.530665
  wrist_roll_joint: -2.241203
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
