# table class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-table-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.386148
  shoulder_pan_joint: 0.060182
  shoulder_lift_joint: 0.328581
  upperarm_roll_joint: 0.258273
  elbow_flex_joint: 1.466125
  forearm_roll_joint: -0.132976
  wrist_flex_joint: -1.770757
  wrist_roll_joint: -0.272861
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
