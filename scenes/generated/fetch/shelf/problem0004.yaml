# shelf class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-shelf-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.368135
  shoulder_pan_joint: 0.109118
  shoulder_lift_joint: 0.851658
  upperarm_roll_joint: 0.790245
  elbow_flex_joint: -1.656601
  forearm_roll_joint: 2.54741
  wrist_flex_joint: -0.55428
  wrist_roll_joint: -3.132007
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
