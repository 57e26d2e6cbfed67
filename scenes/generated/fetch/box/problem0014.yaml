# box class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-box-0014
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
  torso_lift_joint: 0.270347
  shoulder_pan_joint: 1.21235
  shoulder_lift_joint: -0.321616
  upperarm_roll_joint: -2.113139
  elbow_flex_joint: -0.495452
  forearm_roll_joint: -0.950008
  wrist_flex_joint: -1.616094
  wrist_roll_joint: -2.777761
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
