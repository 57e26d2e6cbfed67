# table class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
id: fetch-table-0007
robot: ../../../../robots/fetch.yaml
scene: scene0007.yaml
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
  torso_lift_joint: 0.384997
  shoulder_pan_joint: 0.486585
  shoulder_lift_joint: 1.508047
  upperarm_roll_joint: -1.806381
  elbow_flex_joint: 1.526302
  forearm_roll_joint: -1.581635
  wrist_flex_joint: 0.535639
  wrist_roll_joint: -1.629157
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
