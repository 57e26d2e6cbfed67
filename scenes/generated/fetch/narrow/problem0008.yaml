# narrow class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 22); see manifest.yaml
id: fetch-narrow-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.075753
  shoulder_pan_joint: -1.52653
  shoulder_lift_joint: 0.277026
  upperarm_roll_joint: -1.860283
  elbow_flex_joint: 0.577368
  forearm_roll_joint: -2.679284
  wrist_flex_joint: 0.836101
  wrist_roll_joint: -1.67786
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
