# shelf class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 69); see manifest.yaml
id: fetch-shelf-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.386133
  shoulder_pan_joint: 0.350466
  shoulder_lift_joint: 1.012935
  upperarm_roll_joint: 1.905537
  elbow_flex_joint: 1.689941
  forearm_roll_joint: 2.764663
  wrist_flex_joint: 0.434757
  wrist_roll_joint: 0.87432
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
