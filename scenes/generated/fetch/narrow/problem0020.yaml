# narrow class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 63); see manifest.yaml
id: fetch-narrow-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  torso_lift_joint: 0.385267
  shoulder_pan_joint: 0.880818
  shoulder_lift_joint: -0.837067
  upperarm_roll_joint: 2.376121
  elbow_flex_joint: -0.791747
  forearm_roll_joint: 3.135951
  wrist_flex_joint: 0.203172
  wrist_roll_joint: 0.48801
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
