# narrow class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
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
  torso_lift_joint: 0.224431
  shoulder_pan_joint: -0.4745
  shoulder_lift_joint: -0.081226
  upperarm_roll_joint: -0.233959
  elbow_flex_joint: -0.614373
  forearm_roll_joint: 0.91047
  wrist_flex_joint: 0.773887
  wrist_roll_joint: -0.46346
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
