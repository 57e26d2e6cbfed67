# tall class, instance 8 for fetch: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
id: fetch-tall-0008
robot: ../../../../robots/fetch.yaml
scene: scene0008.yaml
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
  torso_lift_joint: 0.337673
  shoulder_pan_joint: 0.174826
  shoulder_lift_joint: 0.948743
  upperarm_roll_joint: -1.365963
  elbow_flex_joint: -1.39712
  forearm_roll_joint: 1.495554
  wrist_flex_joint: -0.037556
  wrist_roll_joint: -0.887871
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
