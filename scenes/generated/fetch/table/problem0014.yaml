# table class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: fetch-table-0014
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
  torso_lift_joint: 0.279916
  shoulder_pan_joint: 1.6056
  shoulder_lift_joint: 1.418476
  upperarm_roll_joint: 2.650522
  elbow_flex_joint: -1.840284
  forearm_roll_joint: 1.289258
  wrist_flex_joint: 0.577634
  wrist_roll_joint: -1.322518
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
