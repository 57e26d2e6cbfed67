# tall class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 27); see manifest.yaml
id: fetch-tall-0019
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
  torso_lift_joint: 0.38511
  shoulder_pan_joint: -0.214223
  shoulder_lift_joint: 1.184223
  upperarm_roll_joint: 1.713435
  elbow_flex_joint: 1.462364
  forearm_roll_joint: -1.224493
  wrist_flex_joint: -0.909554
  wrist_roll_joint: -1.511267
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
