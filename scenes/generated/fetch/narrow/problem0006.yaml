# narrow class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: fetch-narrow-0006
robot: ../../../../robots/fetch.yaml
scene: scene0006.yaml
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
  torso_lift_joint: 0.341772
  shoulder_pan_joint: 0.690377
  shoulder_lift_joint: -0.690679
  upperarm_roll_joint: 1.402524
  elbow_flex_joint: -1.049608
  forearm_roll_joint: 1.751974
  wrist_flex_joint: -0.576872
  wrist_roll_joint: 2.476493
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
