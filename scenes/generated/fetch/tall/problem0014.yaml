# tall class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 75); see manifest.yaml
id: fetch-tall-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.384739
  shoulder_pan_joint: 0.943519
  shoulder_lift_joint: -0.561656
  upperarm_roll_joint: 0.923062
  elbow_flex_joint: -2.027802
  forearm_roll_joint: 2.224994
  wrist_flex_joint: -1.121593
  wrist_roll_joint: 1.821263
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
