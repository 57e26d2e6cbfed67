# shelf class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: fetch-shelf-0016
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
  torso_lift_joint: 4.5e-05
  shoulder_pan_joint: 0.889996
  shoulder_lift_joint: -1.044475
  upperarm_roll_joint: 1.30188
  elbow_flex_joint: -1.769038
  forearm_roll_joint: 2.091491
  wrist_flex_joint: -1.214272
  wrist_roll_joint: 1.528702
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
