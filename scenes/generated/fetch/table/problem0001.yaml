# table class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: fetch-table-0001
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
  torso_lift_joint: 0.312184
  shoulder_pan_joint: 1.305442
  shoulder_lift_joint: 0.231223
  upperarm_roll_joint: -3.101075
  elbow_flex_joint: -1.823523
  forearm_roll_joint: -3.141477
  wrist_flex_joint: -2.054933
  wrist_roll_joint: -0.039385
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
