# narrow class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-narrow-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  torso_lift_joint: 0.224422
  shoulder_pan_joint: -0.474475
  shoulder_lift_joint: -0.081245
  upperarm_roll_joint: -0.233868
  elbow_flex_joint: -0.614344
  forearm_roll_joint: 0.910408
  wrist_flex_joint: 0.773914
  wrist_roll_joint: -0.463496
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
