# shelf class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-shelf-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.323691
  shoulder_pan_joint: 0.647964
  shoulder_lift_joint: -0.882915
  upperarm_roll_joint: -1.282477
  elbow_flex_joint: -1.921041
  forearm_roll_joint: 0.869221
  wrist_flex_joint: 1.144205
  wrist_roll_joint: 1.675924
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
