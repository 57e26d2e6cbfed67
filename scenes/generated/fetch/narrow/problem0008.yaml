# narrow class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-narrow-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.26429
  shoulder_pan_joint: 1.563294
  shoulder_lift_joint: -0.660824
  upperarm_roll_joint: -1.135464
  elbow_flex_joint: -0.583283
  forearm_roll_joint: 0.664088
  wrist_flex_joint: 1.055648
  wrist_roll_joint: 0.644494
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
