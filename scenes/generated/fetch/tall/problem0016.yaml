# tall class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: fetch-tall-0016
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
  torso_lift_joint: 0.000245
  shoulder_pan_joint: 1.046782
  shoulder_lift_joint: 0.331087
  upperarm_roll_joint: 1.168976
  elbow_flex_joint: -2.249974
  forearm_roll_joint: 2.699555
  wrist_flex_joint: -0.899316
  wrist_roll_joint: 2.250289
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
