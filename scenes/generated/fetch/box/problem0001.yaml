# box class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: fetch-box-0001
robot: ../../../../robots/fetch.yaml
scene: scene0001.yaml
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
  torso_lift_joint: 0.281773
  shoulder_pan_joint: 1.197459
  shoulder_lift_joint: 0.190091
  upperarm_roll_joint: 1.95789
  elbow_flex_joint: 0.560248
  forearm_roll_joint: 1.143165
  wrist_flex_joint: -1.60773
  wrist_roll_joint: -2.725325
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
