# tall class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
id: fetch-tall-0012
robot: ../../../../robots/fetch.yaml
scene: scene0012.yaml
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
  torso_lift_joint: 0.286179
  shoulder_pan_joint: -1.603076
  shoulder_lift_joint: 0.731312
  upperarm_roll_joint: -1.710618
  elbow_flex_joint: 1.383992
  forearm_roll_joint: -2.40061
  wrist_flex_joint: 1.610292
  wrist_roll_joint: -1.592922
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
