# table class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-table-0015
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
  torso_lift_joint: 0.315635
  shoulder_pan_joint: 1.48673
  shoulder_lift_joint: 1.184056
  upperarm_roll_joint: -2.211738
  elbow_flex_joint: 1.671186
  forearm_roll_joint: 0.55987
  wrist_flex_joint: -0.485586
  wrist_roll_joint: 2.318089
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
