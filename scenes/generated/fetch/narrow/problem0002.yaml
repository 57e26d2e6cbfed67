# narrow class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
id: fetch-narrow-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.158455
  shoulder_pan_joint: 0.230187
  shoulder_lift_joint: 0.574635
  upperarm_roll_joint: 0.622004
  elbow_flex_joint: -1.678644
  forearm_roll_joint: -0.468219
  wrist_flex_joint: 0.857548
  wrist_roll_joint: -0.227678
description: 'narrow: grasp Can5 (start: home; goal: IK of the grasp pose)'
