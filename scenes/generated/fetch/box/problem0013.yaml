# box class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: fetch-box-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.375468
  shoulder_pan_joint: -0.133492
  shoulder_lift_joint: -0.197402
  upperarm_roll_joint: 2.577073
  elbow_flex_joint: -0.99678
  forearm_roll_joint: -2.434508
  wrist_flex_joint: 0.939896
  wrist_roll_joint: -0.227436
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
