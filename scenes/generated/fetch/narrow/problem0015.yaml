# narrow class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
id: fetch-narrow-0015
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
  torso_lift_joint: 0.37538
  shoulder_pan_joint: -0.244499
  shoulder_lift_joint: 0.886065
  upperarm_roll_joint: -0.139633
  elbow_flex_joint: -1.212577
  forearm_roll_joint: 2.257444
  wrist_flex_joint: -0.535379
  wrist_roll_joint: -2.236228
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
