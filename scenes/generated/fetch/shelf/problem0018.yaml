# shelf class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 74); see manifest.yaml
id: fetch-shelf-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.335344
  shoulder_pan_joint: -0.59727
  shoulder_lift_joint: -0.384272
  upperarm_roll_joint: -1.298142
  elbow_flex_joint: 1.796296
  forearm_roll_joint: -0.184855
  wrist_flex_joint: -1.16594
  wrist_roll_joint: 1.206893
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
