# shelf class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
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
  torso_lift_joint: 0.336141
  shoulder_pan_joint: -0.476322
  shoulder_lift_joint: -0.684218
  upperarm_roll_joint: 1.423913
  elbow_flex_joint: 1.820482
  forearm_roll_joint: -0.015431
  wrist_flex_joint: -0.419766
  wrist_roll_joint: -0.859413
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
