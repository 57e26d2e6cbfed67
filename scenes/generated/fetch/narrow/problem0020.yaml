# narrow class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 66); see manifest.yaml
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
  torso_lift_joint: 0.232284
  shoulder_pan_joint: -1.605515
  shoulder_lift_joint: -0.427284
  upperarm_roll_joint: 1.872294
  elbow_flex_joint: -0.495907
  forearm_roll_joint: -0.589279
  wrist_flex_joint: 1.09534
  wrist_roll_joint: -1.302267
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
