# box class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
id: fetch-box-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.383844
  shoulder_pan_joint: 0.131013
  shoulder_lift_joint: -0.397922
  upperarm_roll_joint: 3.087769
  elbow_flex_joint: -0.985406
  forearm_roll_joint: 0.059567
  wrist_flex_joint: -0.984649
  wrist_roll_joint: -2.963454
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
