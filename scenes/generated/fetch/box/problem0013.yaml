# box class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 24); see manifest.yaml
id: fetch-box-0013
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
  torso_lift_joint: 0.115333
  shoulder_pan_joint: 1.023749
  shoulder_lift_joint: -0.609107
  upperarm_roll_joint: 0.394383
  elbow_flex_joint: 0.708507
  forearm_roll_joint: -0.321168
  wrist_flex_joint: 1.512468
  wrist_roll_joint: 0.292332
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
