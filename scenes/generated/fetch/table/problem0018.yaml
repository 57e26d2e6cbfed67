# table class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
id: fetch-table-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.186553
  shoulder_pan_joint: 0.590655
  shoulder_lift_joint: 0.329693
  upperarm_roll_joint: 0.993214
  elbow_flex_joint: 2.221373
  forearm_roll_joint: 2.551154
  wrist_flex_joint: 1.721333
  wrist_roll_joint: 1.789998
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
