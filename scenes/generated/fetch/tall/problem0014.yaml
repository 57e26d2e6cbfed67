# tall class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 27); see manifest.yaml
id: fetch-tall-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.385119
  shoulder_pan_joint: -0.21422
  shoulder_lift_joint: 1.184229
  upperarm_roll_joint: 1.713434
  elbow_flex_joint: 1.462338
  forearm_roll_joint: -1.224518
  wrist_flex_joint: -0.909549
  wrist_roll_joint: -1.511235
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
