# tall class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: fetch-tall-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.377086
  shoulder_pan_joint: 0.692792
  shoulder_lift_joint: -1.165941
  upperarm_roll_joint: 1.584385
  elbow_flex_joint: 1.769479
  forearm_roll_joint: 1.123424
  wrist_flex_joint: -1.373744
  wrist_roll_joint: -1.390164
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
