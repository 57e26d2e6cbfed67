# box class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
id: fetch-box-0009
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
  torso_lift_joint: 0.14709
  shoulder_pan_joint: -1.207095
  shoulder_lift_joint: -0.333683
  upperarm_roll_joint: 2.300222
  elbow_flex_joint: -0.515019
  forearm_roll_joint: 0.781939
  wrist_flex_joint: -1.545683
  wrist_roll_joint: 2.890104
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
