# narrow class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 1); see manifest.yaml
id: fetch-narrow-0001
robot: ../../../../robots/fetch.yaml
scene: scene0001.yaml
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
  torso_lift_joint: 0.385459
  shoulder_pan_joint: -0.283106
  shoulder_lift_joint: -0.708518
  upperarm_roll_joint: 2.73706
  elbow_flex_joint: -0.454365
  forearm_roll_joint: 2.518486
  wrist_flex_joint: 0.456417
  wrist_roll_joint: 0.887309
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
