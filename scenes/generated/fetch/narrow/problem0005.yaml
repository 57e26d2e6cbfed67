# narrow class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: fetch-narrow-0005
robot: ../../../../robots/fetch.yaml
scene: scene0005.yaml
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
  torso_lift_joint: 0.006497
  shoulder_pan_joint: 0.430513
  shoulder_lift_joint: 0.295246
  upperarm_roll_joint: 0.064357
  elbow_flex_joint: -1.503068
  forearm_roll_joint: 2.932267
  wrist_flex_joint: -1.202531
  wrist_roll_joint: -3.127855
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
