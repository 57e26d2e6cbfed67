# table class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: fetch-table-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  torso_lift_joint: 0.270419
  shoulder_pan_joint: 0.799312
  shoulder_lift_joint: 0.452223
  upperarm_roll_joint: 2.1858
  elbow_flex_joint: -2.012986
  forearm_roll_joint: 0.671338
  wrist_flex_joint: 1.663158
  wrist_roll_joint: -1.857998
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
