# tall class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 9); see manifest.yaml
id: fetch-tall-0007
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
  torso_lift_joint: 0.380968
  shoulder_pan_joint: 0.644661
  shoulder_lift_joint: 1.518
  upperarm_roll_joint: 1.643922
  elbow_flex_joint: -1.619932
  forearm_roll_joint: 2.088108
  wrist_flex_joint: -0.083638
  wrist_roll_joint: -2.14241
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
