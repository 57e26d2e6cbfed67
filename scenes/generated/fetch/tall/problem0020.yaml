# tall class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
id: fetch-tall-0020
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
  torso_lift_joint: 0.036215
  shoulder_pan_joint: 1.571645
  shoulder_lift_joint: -0.998066
  upperarm_roll_joint: -0.354729
  elbow_flex_joint: 2.175746
  forearm_roll_joint: -2.705593
  wrist_flex_joint: 1.1106
  wrist_roll_joint: -3.140835
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
