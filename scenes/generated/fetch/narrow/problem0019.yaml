# narrow class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 65); see manifest.yaml
id: fetch-narrow-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.06515
  shoulder_pan_joint: -0.51026
  shoulder_lift_joint: 1.195741
  upperarm_roll_joint: 0.090003
  elbow_flex_joint: -1.092274
  forearm_roll_joint: 3.103533
  wrist_flex_joint: 0.104792
  wrist_roll_joint: -3.136674
description: 'narrow: grasp Can1 (start: home; goal: IK of the grasp pose)'
