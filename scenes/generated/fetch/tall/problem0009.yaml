# tall class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 48); see manifest.yaml
id: fetch-tall-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.297144
  shoulder_pan_joint: -0.18506
  shoulder_lift_joint: 0.886573
  upperarm_roll_joint: -1.579071
  elbow_flex_joint: -1.656356
  forearm_roll_joint: -0.746122
  wrist_flex_joint: 0.415591
  wrist_roll_joint: 1.419101
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
