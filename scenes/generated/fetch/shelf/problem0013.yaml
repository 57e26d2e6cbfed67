# shelf class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
id: fetch-shelf-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.287923
  shoulder_pan_joint: 0.586059
  shoulder_lift_joint: 0.565059
  upperarm_roll_joint: 1.129922
  elbow_flex_joint: 1.97187
  forearm_roll_joint: 2.455336
  wrist_flex_joint: 1.621648
  wrist_roll_joint: 1.694014
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
