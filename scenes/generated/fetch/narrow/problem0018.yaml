# narrow class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 62); see manifest.yaml
id: fetch-narrow-0018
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
  torso_lift_joint: 0.328307
  shoulder_pan_joint: 0.841626
  shoulder_lift_joint: 0.593863
  upperarm_roll_joint: 2.230893
  elbow_flex_joint: 1.13705
  forearm_roll_joint: 2.466757
  wrist_flex_joint: 0.971998
  wrist_roll_joint: 1.293693
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
