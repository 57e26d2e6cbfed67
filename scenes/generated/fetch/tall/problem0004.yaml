# tall class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 4); see manifest.yaml
id: fetch-tall-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.385992
  shoulder_pan_joint: -0.890037
  shoulder_lift_joint: 1.244841
  upperarm_roll_joint: 2.348978
  elbow_flex_joint: 1.310551
  forearm_roll_joint: -1.369141
  wrist_flex_joint: -0.750202
  wrist_roll_joint: -1.53184
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
