# narrow class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
id: fetch-narrow-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.258926
  shoulder_pan_joint: 0.001375
  shoulder_lift_joint: -0.374112
  upperarm_roll_joint: -1.419885
  elbow_flex_joint: 0.648854
  forearm_roll_joint: -0.51472
  wrist_flex_joint: -0.900592
  wrist_roll_joint: 1.837594
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
