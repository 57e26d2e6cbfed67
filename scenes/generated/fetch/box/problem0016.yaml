# box class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: fetch-box-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.33208
  shoulder_pan_joint: -0.49918
  shoulder_lift_joint: -0.245071
  upperarm_roll_joint: 0.897604
  elbow_flex_joint: 1.047698
  forearm_roll_joint: -0.976706
  wrist_flex_joint: 1.156262
  wrist_roll_joint: 0.688033
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
