# table class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: fetch-table-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.329188
  shoulder_pan_joint: 1.486768
  shoulder_lift_joint: 1.293546
  upperarm_roll_joint: -0.795492
  elbow_flex_joint: 1.822675
  forearm_roll_joint: 1.282681
  wrist_flex_joint: -0.537875
  wrist_roll_joint: 1.676734
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
