# box class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 9); see manifest.yaml
id: fetch-box-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.383158
  shoulder_pan_joint: -1.426446
  shoulder_lift_joint: 0.020212
  upperarm_roll_joint: 1.13353
  elbow_flex_joint: 0.892681
  forearm_roll_joint: 1.839965
  wrist_flex_joint: -1.22134
  wrist_roll_joint: -2.646525
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
