# tall class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: fetch-tall-0001
robot: ../../../../robots/fetch.yaml
scene: scene0001.yaml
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
  torso_lift_joint: 0.386004
  shoulder_pan_joint: -0.074909
  shoulder_lift_joint: 1.475632
  upperarm_roll_joint: 1.66254
  elbow_flex_joint: 1.58828
  forearm_roll_joint: 1.897389
  wrist_flex_joint: 0.1132
  wrist_roll_joint: 1.33756
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
