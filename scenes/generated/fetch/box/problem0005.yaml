# box class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: fetch-box-0005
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
  torso_lift_joint: 0.376585
  shoulder_pan_joint: 0.308918
  shoulder_lift_joint: -0.086282
  upperarm_roll_joint: 0.200579
  elbow_flex_joint: 0.456144
  forearm_roll_joint: 2.927652
  wrist_flex_joint: -1.207414
  wrist_roll_joint: 2.916769
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
