# narrow class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 9); see manifest.yaml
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
  torso_lift_joint: 0.166953
  shoulder_pan_joint: -0.29654
  shoulder_lift_joint: 0.910593
  upperarm_roll_joint: 1.391504
  elbow_flex_joint: -0.627454
  forearm_roll_joint: 2.297122
  wrist_flex_joint: 0.612912
  wrist_roll_joint: -3.12948
description: 'narrow: grasp Can1 (start: home; goal: IK of the grasp pose)'
