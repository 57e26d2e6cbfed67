# shelf class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 23); see manifest.yaml
id: fetch-shelf-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.385303
  shoulder_pan_joint: -0.989123
  shoulder_lift_joint: 1.516433
  upperarm_roll_joint: -2.362522
  elbow_flex_joint: 1.408595
  forearm_roll_joint: -1.254236
  wrist_flex_joint: 0.342735
  wrist_roll_joint: -1.945813
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
