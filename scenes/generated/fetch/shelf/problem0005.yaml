# shelf class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 5); see manifest.yaml
id: fetch-shelf-0005
robot: ../../../../robots/fetch.yaml
scene: scene0005.yaml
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
  torso_lift_joint: 0.017212
  shoulder_pan_joint: 1.596671
  shoulder_lift_joint: -0.612538
  upperarm_roll_joint: 1.13301
  elbow_flex_joint: -1.862967
  forearm_roll_joint: 2.267537
  wrist_flex_joint: -0.834707
  wrist_roll_joint: 1.797477
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
