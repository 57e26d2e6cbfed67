# table class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-table-0001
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
  torso_lift_joint: 0.000134
  shoulder_pan_joint: -1.406797
  shoulder_lift_joint: -0.699636
  upperarm_roll_joint: 1.053244
  elbow_flex_joint: 2.067798
  forearm_roll_joint: 0.250183
  wrist_flex_joint: -1.255122
  wrist_roll_joint: -0.832525
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
