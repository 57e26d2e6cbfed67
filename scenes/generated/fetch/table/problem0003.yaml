# table class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-table-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  shoulder_pan_joint: 0.060233
  shoulder_lift_joint: 0.328564
  upperarm_roll_joint: 0.25821
  elbow_flex_joint: 1.466129
  forearm_roll_joint: -0.132902
  wrist_flex_joint: -1.770767
  wrist_roll_joint: -0.272786
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
