# tall class, instance 5 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-tall-0005
robot: ../../../../robots/fetch.yaml
scene: scene0005.yaml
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
  torso_lift_joint: 0.039943
  shoulder_pan_joint: 0.064195
  shoulder_lift_joint: -1.037232
  upperarm_roll_joint: 1.957134
  elbow_flex_joint: -1.348349
  forearm_roll_joint: 2.060084
  wrist_flex_joint: -1.173074
  wrist_roll_joint: 1.574084
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
