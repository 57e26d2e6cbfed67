# narrow class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 59); see manifest.yaml
id: fetch-narrow-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.386059
  shoulder_pan_joint: -1.590935
  shoulder_lift_joint: 0.573214
  upperarm_roll_joint: -2.668332
  elbow_flex_joint: 1.685732
  forearm_roll_joint: 0.348897
  wrist_flex_joint: -1.219796
  wrist_roll_joint: 2.600902
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
