# narrow class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 56); see manifest.yaml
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
  torso_lift_joint: 0.141827
  shoulder_pan_joint: -0.97863
  shoulder_lift_joint: -0.727134
  upperarm_roll_joint: -1.287378
  elbow_flex_joint: 0.909806
  forearm_roll_joint: 2.187371
  wrist_flex_joint: 0.864089
  wrist_roll_joint: -1.24534
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
