# tall class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
id: fetch-tall-0010
robot: ../../../../robots/fetch.yaml
scene: scene0010.yaml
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
  torso_lift_joint: 0.371129
  shoulder_pan_joint: 0.866591
  shoulder_lift_joint: 0.802349
  upperarm_roll_joint: 1.855894
  elbow_flex_joint: -1.521963
  forearm_roll_joint: 1.163244
  wrist_flex_joint: 0.607286
  wrist_roll_joint: -1.986298
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
