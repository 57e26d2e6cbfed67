# shelf class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-shelf-0012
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
  torso_lift_joint: 0.311513
  shoulder_pan_joint: 0.66896
  shoulder_lift_joint: -1.022541
  upperarm_roll_joint: -1.257665
  elbow_flex_joint: -1.609374
  forearm_roll_joint: -2.053459
  wrist_flex_joint: -1.26314
  wrist_roll_joint: -1.704996
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
