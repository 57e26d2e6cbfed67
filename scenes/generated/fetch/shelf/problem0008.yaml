# shelf class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: fetch-shelf-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.000408
  shoulder_pan_joint: -0.87623
  shoulder_lift_joint: -0.826566
  upperarm_roll_joint: 1.289965
  elbow_flex_joint: 1.391559
  forearm_roll_joint: -2.082637
  wrist_flex_joint: -0.266212
  wrist_roll_joint: 1.365639
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
