# narrow class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-narrow-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.198288
  shoulder_pan_joint: -1.448249
  shoulder_lift_joint: 0.552034
  upperarm_roll_joint: -0.943949
  elbow_flex_joint: -0.550458
  forearm_roll_joint: -2.947235
  wrist_flex_joint: 0.222706
  wrist_roll_joint: -2.569488
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
