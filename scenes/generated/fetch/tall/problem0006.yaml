# tall class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 9); see manifest.yaml
id: fetch-tall-0006
robot: ../../../../robots/fetch.yaml
scene: scene0006.yaml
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
  torso_lift_joint: 0.380967
  shoulder_pan_joint: 0.64466
  shoulder_lift_joint: 1.518
  upperarm_roll_joint: 1.643921
  elbow_flex_joint: -1.619933
  forearm_roll_joint: 2.088108
  wrist_flex_joint: -0.083639
  wrist_roll_joint: -2.142409
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
