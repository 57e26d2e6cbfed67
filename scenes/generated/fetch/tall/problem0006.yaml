# tall class, instance 6 for fetch: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: fetch-tall-0006
robot: ../../../../robots/fetch.yaml
scene: scene0006.yaml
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
  torso_lift_joint: 0.040017
  shoulder_pan_joint: 0.064392
  shoulder_lift_joint: -1.036825
  upperarm_roll_joint: 1.956487
  elbow_flex_joint: -1.348489
  forearm_roll_joint: 2.060594
  wrist_flex_joint: -1.173498
  wrist_roll_joint: 1.574083
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
