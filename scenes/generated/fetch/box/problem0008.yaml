# box class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-box-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.285686
  shoulder_pan_joint: 1.392514
  shoulder_lift_joint: -0.337468
  upperarm_roll_joint: -2.419453
  elbow_flex_joint: -0.549349
  forearm_roll_joint: -0.676617
  wrist_flex_joint: -1.482911
  wrist_roll_joint: -2.912054
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
