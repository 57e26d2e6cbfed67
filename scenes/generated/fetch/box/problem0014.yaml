# box class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: fetch-box-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.332048
  shoulder_pan_joint: -0.499225
  shoulder_lift_joint: -0.245068
  upperarm_roll_joint: 0.89777
  elbow_flex_joint: 1.047701
  forearm_roll_joint: -0.976828
  wrist_flex_joint: 1.156377
  wrist_roll_joint: 0.688081
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
