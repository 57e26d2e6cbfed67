# shelf class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: fetch-shelf-0011
robot: ../../../../robots/fetch.yaml
scene: scene0011.yaml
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
  torso_lift_joint: 0.118008
  shoulder_pan_joint: 1.111611
  shoulder_lift_joint: -0.718144
  upperarm_roll_joint: -2.17264
  elbow_flex_joint: 0.883986
  forearm_roll_joint: -1.937436
  wrist_flex_joint: -0.843369
  wrist_roll_joint: 3.141482
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
