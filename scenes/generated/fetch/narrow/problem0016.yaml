# narrow class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 54); see manifest.yaml
id: fetch-narrow-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.383065
  shoulder_pan_joint: 0.32774
  shoulder_lift_joint: -0.292829
  upperarm_roll_joint: 1.317524
  elbow_flex_joint: 1.134476
  forearm_roll_joint: 1.977136
  wrist_flex_joint: 0.095637
  wrist_roll_joint: 3.108681
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
