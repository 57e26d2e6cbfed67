# tall class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-tall-0012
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
  torso_lift_joint: 0.021517
  shoulder_pan_joint: -0.194635
  shoulder_lift_joint: -0.942065
  upperarm_roll_joint: -1.399829
  elbow_flex_joint: -1.54917
  forearm_roll_joint: -1.735599
  wrist_flex_joint: -0.261357
  wrist_roll_joint: -2.042987
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
