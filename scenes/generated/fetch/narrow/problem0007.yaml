# narrow class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: fetch-narrow-0007
robot: ../../../../robots/fetch.yaml
scene: scene0007.yaml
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
  torso_lift_joint: 0.271717
  shoulder_pan_joint: -0.219871
  shoulder_lift_joint: 0.794724
  upperarm_roll_joint: -1.023161
  elbow_flex_joint: -0.83727
  forearm_roll_joint: -2.48321
  wrist_flex_joint: 0.208377
  wrist_roll_joint: 3.140864
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
