# narrow class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 57); see manifest.yaml
id: fetch-narrow-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.02834
  shoulder_pan_joint: 0.362234
  shoulder_lift_joint: -0.867725
  upperarm_roll_joint: 0.791105
  elbow_flex_joint: 0.450637
  forearm_roll_joint: -0.927805
  wrist_flex_joint: 0.541501
  wrist_roll_joint: 0.323301
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
