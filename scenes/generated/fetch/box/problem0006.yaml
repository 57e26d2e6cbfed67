# box class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: fetch-box-0006
robot: ../../../../robots/fetch.yaml
scene: scene0006.yaml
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
  torso_lift_joint: 0.385892
  shoulder_pan_joint: 0.12222
  shoulder_lift_joint: -0.050099
  upperarm_roll_joint: 1.891394
  elbow_flex_joint: -0.305198
  forearm_roll_joint: 1.249713
  wrist_flex_joint: -1.524015
  wrist_roll_joint: 2.757241
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
