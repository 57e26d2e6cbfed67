# shelf class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
id: fetch-shelf-0015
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
  torso_lift_joint: 0.161306
  shoulder_pan_joint: 0.916448
  shoulder_lift_joint: -0.987561
  upperarm_roll_joint: 1.411101
  elbow_flex_joint: -1.366389
  forearm_roll_joint: 1.968494
  wrist_flex_joint: -0.926688
  wrist_roll_joint: 1.895601
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
