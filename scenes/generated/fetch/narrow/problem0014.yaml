# narrow class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 52); see manifest.yaml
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
  torso_lift_joint: 0.257686
  shoulder_pan_joint: -1.366231
  shoulder_lift_joint: 0.654641
  upperarm_roll_joint: 0.716874
  elbow_flex_joint: -0.462616
  forearm_roll_joint: -1.730377
  wrist_flex_joint: -0.623693
  wrist_roll_joint: 1.074726
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
