# narrow class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 22); see manifest.yaml
id: fetch-narrow-0011
robot: ../../../../robots/fetch.yaml
scene: scene0011.yaml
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
  torso_lift_joint: 0.075909
  shoulder_pan_joint: -1.526632
  shoulder_lift_joint: 0.27724
  upperarm_roll_joint: -1.860341
  elbow_flex_joint: 0.577093
  forearm_roll_joint: -2.678887
  wrist_flex_joint: 0.835964
  wrist_roll_joint: -1.678222
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
