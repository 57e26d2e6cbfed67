# box class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 41); see manifest.yaml
id: fetch-box-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  torso_lift_joint: 0.378174
  shoulder_pan_joint: -0.698776
  shoulder_lift_joint: -0.445521
  upperarm_roll_joint: 3.141592
  elbow_flex_joint: -1.016327
  forearm_roll_joint: 3.141592
  wrist_flex_joint: 0.99999
  wrist_roll_joint: 0.14508
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
