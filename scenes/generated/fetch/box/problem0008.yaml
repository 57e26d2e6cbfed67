# box class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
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
  torso_lift_joint: 0.385523
  shoulder_pan_joint: -0.145221
  shoulder_lift_joint: -0.07713
  upperarm_roll_joint: -1.854721
  elbow_flex_joint: -0.622949
  forearm_roll_joint: -1.294114
  wrist_flex_joint: -1.470259
  wrist_roll_joint: -2.518691
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
