# narrow class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 58); see manifest.yaml
id: fetch-narrow-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.382371
  shoulder_pan_joint: 0.687383
  shoulder_lift_joint: -0.290946
  upperarm_roll_joint: -0.643676
  elbow_flex_joint: -0.636832
  forearm_roll_joint: 3.016421
  wrist_flex_joint: -1.076078
  wrist_roll_joint: -2.465131
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
