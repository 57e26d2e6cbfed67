# shelf class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 48); see manifest.yaml
id: fetch-shelf-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.38604
  shoulder_pan_joint: -0.21083
  shoulder_lift_joint: 0.996378
  upperarm_roll_joint: 1.607942
  elbow_flex_joint: 1.436203
  forearm_roll_joint: 1.755494
  wrist_flex_joint: 0.239005
  wrist_roll_joint: 1.973145
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
