# shelf class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 63); see manifest.yaml
id: fetch-shelf-0020
robot: ../../../../robots/fetch.yaml
scene: scene0020.yaml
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
  shoulder_pan_joint: 1.395254
  shoulder_lift_joint: 1.357972
  upperarm_roll_joint: -2.005241
  elbow_flex_joint: 1.429052
  forearm_roll_joint: 0.147963
  wrist_flex_joint: 0.053146
  wrist_roll_joint: 2.801038
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
