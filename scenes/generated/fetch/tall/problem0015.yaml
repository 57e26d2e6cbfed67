# tall class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 23); see manifest.yaml
id: fetch-tall-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.356772
  shoulder_pan_joint: -0.738404
  shoulder_lift_joint: -0.72864
  upperarm_roll_joint: -1.86845
  elbow_flex_joint: 1.65161
  forearm_roll_joint: 2.301389
  wrist_flex_joint: 1.134832
  wrist_roll_joint: -1.388486
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
