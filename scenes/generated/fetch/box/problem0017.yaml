# box class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: fetch-box-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.386124
  shoulder_pan_joint: -0.161998
  shoulder_lift_joint: -0.485583
  upperarm_roll_joint: 0.348146
  elbow_flex_joint: 0.973873
  forearm_roll_joint: -0.339664
  wrist_flex_joint: 1.132058
  wrist_roll_joint: 0.056238
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
