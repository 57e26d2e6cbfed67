# box class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 38); see manifest.yaml
id: fetch-box-0019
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
  torso_lift_joint: 0.385753
  shoulder_pan_joint: 0.898021
  shoulder_lift_joint: -0.377854
  upperarm_roll_joint: 2.468175
  elbow_flex_joint: -1.281996
  forearm_roll_joint: 0.802143
  wrist_flex_joint: -0.938011
  wrist_roll_joint: 2.477021
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
