# narrow class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 49); see manifest.yaml
id: fetch-narrow-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.382807
  shoulder_pan_joint: -1.288694
  shoulder_lift_joint: 0.380472
  upperarm_roll_joint: 2.724826
  elbow_flex_joint: 1.156942
  forearm_roll_joint: 0.958448
  wrist_flex_joint: -0.731769
  wrist_roll_joint: 2.792999
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
