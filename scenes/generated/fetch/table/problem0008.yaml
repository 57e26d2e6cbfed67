# table class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
id: fetch-table-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.181461
  shoulder_pan_joint: -0.85818
  shoulder_lift_joint: 0.336755
  upperarm_roll_joint: -0.875616
  elbow_flex_joint: 2.219032
  forearm_roll_joint: 0.593757
  wrist_flex_joint: -1.958546
  wrist_roll_joint: 1.260798
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
