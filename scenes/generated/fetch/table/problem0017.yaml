# table class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: fetch-table-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.279914
  shoulder_pan_joint: 1.605592
  shoulder_lift_joint: 1.418474
  upperarm_roll_joint: 2.650517
  elbow_flex_joint: -1.840291
  forearm_roll_joint: 1.289248
  wrist_flex_joint: 0.577639
  wrist_roll_joint: -1.322507
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
