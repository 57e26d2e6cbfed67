# table class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 22); see manifest.yaml
id: fetch-table-0013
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
  torso_lift_joint: 0.386137
  shoulder_pan_joint: -0.926484
  shoulder_lift_joint: 1.517856
  upperarm_roll_joint: 0.764011
  elbow_flex_joint: -1.417145
  forearm_roll_joint: -1.367822
  wrist_flex_joint: -0.453743
  wrist_roll_joint: 1.305153
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
