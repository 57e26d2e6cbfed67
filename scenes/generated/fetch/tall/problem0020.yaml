# tall class, instance 20 for fetch: made by `hyperplan problems generate` (seed 0, attempt 29); see manifest.yaml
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
  torso_lift_joint: 0.162182
  shoulder_pan_joint: 0.751654
  shoulder_lift_joint: -0.82126
  upperarm_roll_joint: -1.935159
  elbow_flex_joint: 2.201979
  forearm_roll_joint: 2.433719
  wrist_flex_joint: 1.023084
  wrist_roll_joint: -1.850821
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
