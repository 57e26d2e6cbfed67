# shelf class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-shelf-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.222994
  shoulder_pan_joint: 1.159006
  shoulder_lift_joint: -0.951879
  upperarm_roll_joint: 0.833268
  elbow_flex_joint: 0.969214
  forearm_roll_joint: 1.218329
  wrist_flex_joint: -0.972574
  wrist_roll_joint: -1.740216
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
