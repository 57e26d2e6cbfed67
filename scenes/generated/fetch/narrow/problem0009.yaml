# narrow class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-narrow-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.016566
  shoulder_pan_joint: 1.604883
  shoulder_lift_joint: 0.884064
  upperarm_roll_joint: 2.521752
  elbow_flex_joint: 0.846861
  forearm_roll_joint: 1.827528
  wrist_flex_joint: 0.798454
  wrist_roll_joint: 1.747001
description: 'narrow: grasp Can1 (start: home; goal: IK of the grasp pose)'
