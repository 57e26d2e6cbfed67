# box class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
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
  torso_lift_joint: 0.38555
  shoulder_pan_joint: -0.145247
  shoulder_lift_joint: -0.076969
  upperarm_roll_joint: -1.85432
  elbow_flex_joint: -0.622939
  forearm_roll_joint: -1.294536
  wrist_flex_joint: -1.470353
  wrist_roll_joint: -2.518652
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
