# table class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: fetch-table-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.385854
  shoulder_pan_joint: -1.591142
  shoulder_lift_joint: 1.43685
  upperarm_roll_joint: -2.43271
  elbow_flex_joint: -1.97957
  forearm_roll_joint: 1.960208
  wrist_flex_joint: -0.821164
  wrist_roll_joint: -1.994461
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
