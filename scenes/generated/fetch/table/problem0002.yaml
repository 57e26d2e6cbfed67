# table class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-table-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.000136
  shoulder_pan_joint: -1.40683
  shoulder_lift_joint: -0.699563
  upperarm_roll_joint: 1.053319
  elbow_flex_joint: 2.067789
  forearm_roll_joint: 0.250168
  wrist_flex_joint: -1.255148
  wrist_roll_joint: -0.832609
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
