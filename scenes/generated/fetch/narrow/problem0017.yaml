# narrow class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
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
  torso_lift_joint: 0.000227
  shoulder_pan_joint: -0.095869
  shoulder_lift_joint: 0.100367
  upperarm_roll_joint: 1.625873
  elbow_flex_joint: 0.767188
  forearm_roll_joint: 0.054227
  wrist_flex_joint: 0.206713
  wrist_roll_joint: -1.737773
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
