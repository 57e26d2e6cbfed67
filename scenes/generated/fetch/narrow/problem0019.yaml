# narrow class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 61); see manifest.yaml
id: fetch-narrow-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.382016
  shoulder_pan_joint: 1.258091
  shoulder_lift_joint: -0.179319
  upperarm_roll_joint: -0.47826
  elbow_flex_joint: 1.198867
  forearm_roll_joint: -2.32951
  wrist_flex_joint: 0.847456
  wrist_roll_joint: 3.102161
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
