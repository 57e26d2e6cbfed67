# box class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
id: fetch-box-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.384187
  shoulder_pan_joint: 0.130962
  shoulder_lift_joint: -0.397279
  upperarm_roll_joint: 3.087897
  elbow_flex_joint: -0.985255
  forearm_roll_joint: 0.059461
  wrist_flex_joint: -0.98415
  wrist_roll_joint: -2.963389
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
