# shelf class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: fetch-shelf-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  torso_lift_joint: 0.079592
  shoulder_pan_joint: 1.045577
  shoulder_lift_joint: -0.410365
  upperarm_roll_joint: -1.297798
  elbow_flex_joint: 2.073733
  forearm_roll_joint: 0.485969
  wrist_flex_joint: -0.585929
  wrist_roll_joint: 0.738505
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
