# shelf class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-shelf-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.311512
  shoulder_pan_joint: 0.668961
  shoulder_lift_joint: -1.022539
  upperarm_roll_joint: -1.257663
  elbow_flex_joint: -1.609373
  forearm_roll_joint: -2.05346
  wrist_flex_joint: -1.263142
  wrist_roll_joint: -1.704998
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
