# tall class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-tall-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.02147
  shoulder_pan_joint: -0.194646
  shoulder_lift_joint: -0.942213
  upperarm_roll_joint: -1.399901
  elbow_flex_joint: -1.549032
  forearm_roll_joint: -1.735061
  wrist_flex_joint: -0.261261
  wrist_roll_joint: -2.04339
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
