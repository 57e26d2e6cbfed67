# box class, instance 12 for fetch: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: fetch-box-0012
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
  torso_lift_joint: 0.27035
  shoulder_pan_joint: 1.212356
  shoulder_lift_joint: -0.32163
  upperarm_roll_joint: -2.113224
  elbow_flex_joint: -0.495462
  forearm_roll_joint: -0.949928
  wrist_flex_joint: -1.616068
  wrist_roll_joint: -2.77777
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
