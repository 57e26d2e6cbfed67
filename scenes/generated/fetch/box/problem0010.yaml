# box class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 20); see manifest.yaml
id: fetch-box-0010
robot: ../../../../robots/fetch.yaml
scene: scene0010.yaml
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
  torso_lift_joint: 0.385522
  shoulder_pan_joint: 1.34731
  shoulder_lift_joint: 0.119611
  upperarm_roll_joint: 1.957736
  elbow_flex_joint: -0.549008
  forearm_roll_joint: -1.843688
  wrist_flex_joint: 1.268924
  wrist_roll_joint: -0.293659
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
