# box class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
id: fetch-box-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.384946
  shoulder_pan_joint: -0.948769
  shoulder_lift_joint: -0.242216
  upperarm_roll_joint: -2.415446
  elbow_flex_joint: -0.877286
  forearm_roll_joint: -0.782405
  wrist_flex_joint: -1.153921
  wrist_roll_joint: -2.954444
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
