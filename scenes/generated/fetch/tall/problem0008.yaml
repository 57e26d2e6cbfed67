# tall class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 46); see manifest.yaml
id: fetch-tall-0008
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
  torso_lift_joint: 0.016216
  shoulder_pan_joint: 0.150262
  shoulder_lift_joint: -1.074525
  upperarm_roll_joint: -1.585987
  elbow_flex_joint: 1.51447
  forearm_roll_joint: 1.980011
  wrist_flex_joint: 0.574586
  wrist_roll_joint: -1.466232
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
