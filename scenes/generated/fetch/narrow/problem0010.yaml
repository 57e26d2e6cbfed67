# narrow class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-narrow-0010
robot: ../../../../robots/fetch.yaml
scene: scene0010.yaml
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
  torso_lift_joint: 0.30426
  shoulder_pan_joint: 1.359481
  shoulder_lift_joint: -0.123152
  upperarm_roll_joint: -0.860603
  elbow_flex_joint: 0.932332
  forearm_roll_joint: 0.48671
  wrist_flex_joint: -0.519796
  wrist_roll_joint: 0.454057
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
