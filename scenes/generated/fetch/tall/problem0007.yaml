# tall class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: fetch-tall-0007
robot: ../../../../robots/fetch.yaml
scene: scene0007.yaml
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
  torso_lift_joint: 0.384342
  shoulder_pan_joint: -0.275879
  shoulder_lift_joint: 1.218894
  upperarm_roll_joint: 1.292391
  elbow_flex_joint: 1.638647
  forearm_roll_joint: 1.886782
  wrist_flex_joint: 0.952206
  wrist_roll_joint: 1.608691
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
