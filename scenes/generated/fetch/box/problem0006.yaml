# box class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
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
  torso_lift_joint: 0.377882
  shoulder_pan_joint: 0.308404
  shoulder_lift_joint: -0.080551
  upperarm_roll_joint: 0.206817
  elbow_flex_joint: 0.448527
  forearm_roll_joint: 2.921128
  wrist_flex_joint: -1.210523
  wrist_roll_joint: 2.917523
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
