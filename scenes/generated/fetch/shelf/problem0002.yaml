# shelf class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
id: fetch-shelf-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.323481
  shoulder_pan_joint: -0.297697
  shoulder_lift_joint: -0.400216
  upperarm_roll_joint: -1.731124
  elbow_flex_joint: 2.200813
  forearm_roll_joint: -0.46174
  wrist_flex_joint: -1.961699
  wrist_roll_joint: 1.450726
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
