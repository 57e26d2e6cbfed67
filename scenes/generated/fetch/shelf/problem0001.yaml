# shelf class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: fetch-shelf-0001
robot: ../../../../robots/fetch.yaml
scene: scene0001.yaml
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
  torso_lift_joint: 0.275745
  shoulder_pan_joint: 1.044792
  shoulder_lift_joint: 1.507652
  upperarm_roll_joint: 2.070297
  elbow_flex_joint: 1.704246
  forearm_roll_joint: 1.775206
  wrist_flex_joint: 0.840513
  wrist_roll_joint: 1.350565
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
