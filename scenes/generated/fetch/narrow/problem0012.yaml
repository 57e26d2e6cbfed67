# narrow class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-narrow-0012
robot: ../../../../robots/fetch.yaml
scene: scene0012.yaml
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
  torso_lift_joint: 0.016799
  shoulder_pan_joint: 1.604874
  shoulder_lift_joint: 0.883921
  upperarm_roll_joint: 2.521182
  elbow_flex_joint: 0.846002
  forearm_roll_joint: 1.827173
  wrist_flex_joint: 0.798617
  wrist_roll_joint: 1.748138
description: 'narrow: grasp Can1 (start: home; goal: IK of the grasp pose)'
