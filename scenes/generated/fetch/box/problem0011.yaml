# box class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
id: fetch-box-0011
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
  torso_lift_joint: 0.385516
  shoulder_pan_joint: 1.347313
  shoulder_lift_joint: 0.119596
  upperarm_roll_joint: 1.957751
  elbow_flex_joint: -0.549019
  forearm_roll_joint: -1.843706
  wrist_flex_joint: 1.268927
  wrist_roll_joint: -0.293663
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
