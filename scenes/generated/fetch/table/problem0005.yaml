# table class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: fetch-table-0005
robot: ../../../../robots/fetch.yaml
scene: scene0005.yaml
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
  torso_lift_joint: 0.157907
  shoulder_pan_joint: -0.600654
  shoulder_lift_joint: 1.455155
  upperarm_roll_joint: -1.414014
  elbow_flex_joint: -2.250601
  forearm_roll_joint: -0.27435
  wrist_flex_joint: 0.738146
  wrist_roll_joint: 0.321432
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
