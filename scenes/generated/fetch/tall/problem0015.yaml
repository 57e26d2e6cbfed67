# tall class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 81); see manifest.yaml
id: fetch-tall-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.386131
  shoulder_pan_joint: 0.350136
  shoulder_lift_joint: -1.166427
  upperarm_roll_joint: 2.006671
  elbow_flex_joint: -1.612744
  forearm_roll_joint: -3.139242
  wrist_flex_joint: -0.220506
  wrist_roll_joint: 0.362388
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
