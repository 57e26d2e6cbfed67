# tall class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: fetch-tall-0018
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
  torso_lift_joint: 0.269176
  shoulder_pan_joint: -1.076165
  shoulder_lift_joint: 1.388175
  upperarm_roll_joint: -1.473319
  elbow_flex_joint: -1.945368
  forearm_roll_joint: -0.433084
  wrist_flex_joint: 0.465518
  wrist_roll_joint: 0.576895
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
