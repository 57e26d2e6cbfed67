# tall class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-tall-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  torso_lift_joint: 0.385993
  shoulder_pan_joint: -0.890037
  shoulder_lift_joint: 1.244841
  upperarm_roll_joint: 2.348976
  elbow_flex_joint: 1.310549
  forearm_roll_joint: -1.369142
  wrist_flex_joint: -0.750202
  wrist_roll_joint: -1.531838
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
