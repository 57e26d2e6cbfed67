# box class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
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
  torso_lift_joint: 0.361263
  shoulder_pan_joint: -1.292154
  shoulder_lift_joint: 0.405109
  upperarm_roll_joint: 0.338579
  elbow_flex_joint: -0.530672
  forearm_roll_joint: -0.311792
  wrist_flex_joint: 1.669784
  wrist_roll_joint: -0.130143
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
