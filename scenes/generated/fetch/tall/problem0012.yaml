# tall class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 68); see manifest.yaml
id: fetch-tall-0012
robot: ../../../../robots/fetch.yaml
scene: scene0012.yaml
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
  torso_lift_joint: 0.037278
  shoulder_pan_joint: 0.789207
  shoulder_lift_joint: -0.603015
  upperarm_roll_joint: 0.825288
  elbow_flex_joint: -1.917057
  forearm_roll_joint: -1.051141
  wrist_flex_joint: 1.107955
  wrist_roll_joint: -1.18938
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
