# table class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: fetch-table-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.159038
  shoulder_pan_joint: -0.609936
  shoulder_lift_joint: 1.444775
  upperarm_roll_joint: -1.430674
  elbow_flex_joint: -2.245691
  forearm_roll_joint: -0.285299
  wrist_flex_joint: 0.737247
  wrist_roll_joint: 0.340904
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
