# shelf class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: fetch-shelf-0015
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
  torso_lift_joint: 0.002163
  shoulder_pan_joint: 0.700939
  shoulder_lift_joint: -1.112295
  upperarm_roll_joint: 1.613954
  elbow_flex_joint: 1.79321
  forearm_roll_joint: -2.063231
  wrist_flex_joint: 1.427576
  wrist_roll_joint: 1.752829
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
