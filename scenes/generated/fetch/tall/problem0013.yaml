# tall class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: fetch-tall-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.367122
  shoulder_pan_joint: 1.598475
  shoulder_lift_joint: 1.192256
  upperarm_roll_joint: -2.49566
  elbow_flex_joint: 1.275872
  forearm_roll_joint: 1.368956
  wrist_flex_joint: 0.499462
  wrist_roll_joint: 1.545154
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
