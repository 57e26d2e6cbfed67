# shelf class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 7); see manifest.yaml
id: fetch-shelf-0006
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
  torso_lift_joint: 0.207113
  shoulder_pan_joint: 1.032391
  shoulder_lift_joint: -1.077919
  upperarm_roll_joint: -1.629211
  elbow_flex_joint: -1.303989
  forearm_roll_joint: 1.193784
  wrist_flex_joint: 1.029394
  wrist_roll_joint: 1.328492
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
