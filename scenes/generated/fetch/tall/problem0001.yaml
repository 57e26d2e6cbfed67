# tall class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 1); see manifest.yaml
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
  torso_lift_joint: 0.002178
  shoulder_pan_joint: -0.390996
  shoulder_lift_joint: -0.892845
  upperarm_roll_joint: 1.379227
  elbow_flex_joint: -1.452596
  forearm_roll_joint: -0.968903
  wrist_flex_joint: 1.217595
  wrist_roll_joint: -1.344595
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
