# narrow class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
id: fetch-narrow-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  torso_lift_joint: 0.058097
  shoulder_pan_joint: 0.030673
  shoulder_lift_joint: 0.503441
  upperarm_roll_joint: 2.496008
  elbow_flex_joint: 0.846565
  forearm_roll_joint: 0.954086
  wrist_flex_joint: -0.221643
  wrist_roll_joint: 2.764576
description: 'narrow: grasp Can3 (start: home; goal: IK of the grasp pose)'
