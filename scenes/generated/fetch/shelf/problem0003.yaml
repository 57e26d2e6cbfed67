# shelf class, instance 3 for fetch: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
id: fetch-shelf-0003
robot: ../../../../robots/fetch.yaml
scene: scene0003.yaml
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
  torso_lift_joint: 0.027415
  shoulder_pan_joint: 0.426843
  shoulder_lift_joint: -0.756936
  upperarm_roll_joint: -1.847559
  elbow_flex_joint: -1.589792
  forearm_roll_joint: 0.697852
  wrist_flex_joint: 1.235107
  wrist_roll_joint: 1.796868
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
