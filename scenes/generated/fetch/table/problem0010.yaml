# table class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
id: fetch-table-0010
robot: ../../../../robots/fetch.yaml
scene: scene0010.yaml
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
  torso_lift_joint: 0.172916
  shoulder_pan_joint: -0.87307
  shoulder_lift_joint: 0.29998
  upperarm_roll_joint: -0.87769
  elbow_flex_joint: 2.24222
  forearm_roll_joint: 0.559476
  wrist_flex_joint: -1.980957
  wrist_roll_joint: 1.244362
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
