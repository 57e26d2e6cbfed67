# tall class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: fetch-tall-0011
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
  torso_lift_joint: 0.367776
  shoulder_pan_joint: 1.598401
  shoulder_lift_joint: 1.192323
  upperarm_roll_joint: -2.495367
  elbow_flex_joint: 1.273931
  forearm_roll_joint: 1.365227
  wrist_flex_joint: 0.499506
  wrist_roll_joint: 1.54935
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
