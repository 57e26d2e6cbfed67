# box class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 5); see manifest.yaml
id: fetch-box-0003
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
  torso_lift_joint: 0.376633
  shoulder_pan_joint: 0.322018
  shoulder_lift_joint: -0.113631
  upperarm_roll_joint: 0.624148
  elbow_flex_joint: 0.595939
  forearm_roll_joint: 2.470263
  wrist_flex_joint: -1.203939
  wrist_roll_joint: -2.812395
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
