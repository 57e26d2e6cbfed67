# shelf class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 58); see manifest.yaml
id: fetch-shelf-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.006649
  shoulder_pan_joint: -0.814071
  shoulder_lift_joint: -0.876665
  upperarm_roll_joint: 1.125862
  elbow_flex_joint: 2.020926
  forearm_roll_joint: -0.172548
  wrist_flex_joint: -0.720774
  wrist_roll_joint: -0.48998
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
