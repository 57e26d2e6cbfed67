# tall class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-tall-0018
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
  torso_lift_joint: 0.384772
  shoulder_pan_joint: 0.414128
  shoulder_lift_joint: 0.971067
  upperarm_roll_joint: 1.687807
  elbow_flex_joint: 1.301418
  forearm_roll_joint: 2.045681
  wrist_flex_joint: 0.889285
  wrist_roll_joint: 1.773269
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
