# tall class, instance 15 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
id: fetch-tall-0015
robot: ../../../../robots/fetch.yaml
scene: scene0015.yaml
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
  torso_lift_joint: 0.162181
  shoulder_pan_joint: 0.75166
  shoulder_lift_joint: -0.821271
  upperarm_roll_joint: -1.935159
  elbow_flex_joint: 2.201975
  forearm_roll_joint: 2.433714
  wrist_flex_joint: 1.023074
  wrist_roll_joint: -1.850826
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
