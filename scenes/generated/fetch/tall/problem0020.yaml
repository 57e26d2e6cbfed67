# tall class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 94); see manifest.yaml
id: fetch-tall-0020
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
  torso_lift_joint: 0.384977
  shoulder_pan_joint: 0.612608
  shoulder_lift_joint: -1.192199
  upperarm_roll_joint: 1.416016
  elbow_flex_joint: -1.861461
  forearm_roll_joint: -1.029271
  wrist_flex_joint: 0.940917
  wrist_roll_joint: -1.83587
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
