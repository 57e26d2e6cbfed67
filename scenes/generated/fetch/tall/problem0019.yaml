# tall class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 38); see manifest.yaml
id: fetch-tall-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.054919
  shoulder_pan_joint: -0.920236
  shoulder_lift_joint: -0.44689
  upperarm_roll_joint: -0.970362
  elbow_flex_joint: -1.746809
  forearm_roll_joint: 1.424237
  wrist_flex_joint: 0.572506
  wrist_roll_joint: 0.666
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
