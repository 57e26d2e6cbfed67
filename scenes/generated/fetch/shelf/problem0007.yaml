# shelf class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-shelf-0007
robot: ../../../../robots/fetch.yaml
scene: scene0007.yaml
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
  torso_lift_joint: 0.38427
  shoulder_pan_joint: -0.37126
  shoulder_lift_joint: 1.026429
  upperarm_roll_joint: -1.581331
  elbow_flex_joint: -1.509361
  forearm_roll_joint: 2.084225
  wrist_flex_joint: -1.068165
  wrist_roll_joint: -1.5046
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
