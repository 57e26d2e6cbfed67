# box class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: fetch-box-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.323419
  shoulder_pan_joint: 0.114798
  shoulder_lift_joint: -0.307174
  upperarm_roll_joint: 3.060427
  elbow_flex_joint: -0.705262
  forearm_roll_joint: 0.083858
  wrist_flex_joint: -1.174913
  wrist_roll_joint: 2.996612
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
