# narrow class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-narrow-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.304259
  shoulder_pan_joint: 1.359481
  shoulder_lift_joint: -0.123153
  upperarm_roll_joint: -0.860602
  elbow_flex_joint: 0.932333
  forearm_roll_joint: 0.486709
  wrist_flex_joint: -0.519796
  wrist_roll_joint: 0.454056
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
