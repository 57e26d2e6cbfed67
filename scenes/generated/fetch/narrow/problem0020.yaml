# narrow class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
id: fetch-narrow-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  torso_lift_joint: 0.258926
  shoulder_pan_joint: 0.001376
  shoulder_lift_joint: -0.374111
  upperarm_roll_joint: -1.419884
  elbow_flex_joint: 0.648855
  forearm_roll_joint: -0.514719
  wrist_flex_joint: -0.900593
  wrist_roll_joint: 1.837592
description: 'narrow: grasp Can7 (start: home; goal: IK of the grasp pose)'
