# narrow class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 52); see manifest.yaml
id: fetch-narrow-0015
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
  torso_lift_joint: 0.257588
  shoulder_pan_joint: -1.366117
  shoulder_lift_joint: 0.65476
  upperarm_roll_joint: 0.716608
  elbow_flex_joint: -0.463183
  forearm_roll_joint: -1.730677
  wrist_flex_joint: -0.623622
  wrist_roll_joint: 1.07547
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
