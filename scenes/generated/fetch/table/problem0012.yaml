# table class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-table-0012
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
  torso_lift_joint: 0.315635
  shoulder_pan_joint: 1.486731
  shoulder_lift_joint: 1.184057
  upperarm_roll_joint: -2.211736
  elbow_flex_joint: 1.671184
  forearm_roll_joint: 0.559874
  wrist_flex_joint: -0.485584
  wrist_roll_joint: 2.318085
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
