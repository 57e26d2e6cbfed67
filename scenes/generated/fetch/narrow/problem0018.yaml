# narrow class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 48); see manifest.yaml
id: fetch-narrow-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.006415
  shoulder_pan_joint: 1.073812
  shoulder_lift_joint: 0.101433
  upperarm_roll_joint: 0.384754
  elbow_flex_joint: 0.997946
  forearm_roll_joint: -0.002194
  wrist_flex_joint: -1.10653
  wrist_roll_joint: -0.381692
description: 'narrow: grasp Can1 (start: home; goal: IK of the grasp pose)'
