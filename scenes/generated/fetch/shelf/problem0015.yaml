# shelf class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 36); see manifest.yaml
id: fetch-shelf-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.385846
  shoulder_pan_joint: 0.842927
  shoulder_lift_joint: 1.315389
  upperarm_roll_joint: -2.900142
  elbow_flex_joint: 1.226035
  forearm_roll_joint: -1.762889
  wrist_flex_joint: -0.635337
  wrist_roll_joint: -1.40809
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
