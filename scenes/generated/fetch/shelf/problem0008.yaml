# shelf class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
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
  torso_lift_joint: 0.00013
  shoulder_pan_joint: 0.16826
  shoulder_lift_joint: -0.217772
  upperarm_roll_joint: 1.897196
  elbow_flex_joint: 1.589781
  forearm_roll_joint: -2.250197
  wrist_flex_joint: 0.489375
  wrist_roll_joint: 0.853779
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
