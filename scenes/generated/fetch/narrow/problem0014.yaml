# narrow class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 27); see manifest.yaml
id: fetch-narrow-0014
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
  torso_lift_joint: 0.007081
  shoulder_pan_joint: -0.124679
  shoulder_lift_joint: 0.294838
  upperarm_roll_joint: 0.861649
  elbow_flex_joint: -0.660825
  forearm_roll_joint: 0.622237
  wrist_flex_joint: 0.90013
  wrist_roll_joint: -1.374208
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
