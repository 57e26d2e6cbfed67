# table class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 22); see manifest.yaml
id: fetch-table-0010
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
  torso_lift_joint: 0.38615
  shoulder_pan_joint: -0.92649
  shoulder_lift_joint: 1.517852
  upperarm_roll_joint: 0.764009
  elbow_flex_joint: -1.4171
  forearm_roll_joint: -1.367743
  wrist_flex_joint: -0.453754
  wrist_roll_joint: 1.305062
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
