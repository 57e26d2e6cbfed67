# narrow class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: fetch-narrow-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.34177
  shoulder_pan_joint: 0.690374
  shoulder_lift_joint: -0.690669
  upperarm_roll_joint: 1.402504
  elbow_flex_joint: -1.049604
  forearm_roll_joint: 1.751985
  wrist_flex_joint: -0.576886
  wrist_roll_joint: 2.476504
description: 'narrow: grasp Can9 (start: home; goal: IK of the grasp pose)'
