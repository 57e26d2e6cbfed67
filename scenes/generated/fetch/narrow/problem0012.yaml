# narrow class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 38); see manifest.yaml
id: fetch-narrow-0012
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
  torso_lift_joint: 0.084932
  shoulder_pan_joint: -0.048215
  shoulder_lift_joint: -1.133841
  upperarm_roll_joint: -3.027421
  elbow_flex_joint: -0.979592
  forearm_roll_joint: 1.331406
  wrist_flex_joint: -0.694778
  wrist_roll_joint: 1.816822
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
