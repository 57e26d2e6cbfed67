# table class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
id: fetch-table-0006
robot: ../../../../robots/fetch.yaml
scene: scene0006.yaml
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
  torso_lift_joint: 0.386145
  shoulder_pan_joint: 0.481056
  shoulder_lift_joint: 1.516339
  upperarm_roll_joint: -1.821458
  elbow_flex_joint: 1.524412
  forearm_roll_joint: -1.567051
  wrist_flex_joint: 0.526449
  wrist_roll_joint: -1.636151
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
