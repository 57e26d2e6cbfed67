# tall class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: fetch-tall-0017
robot: ../../../../robots/fetch.yaml
scene: scene0017.yaml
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
  torso_lift_joint: 0.085788
  shoulder_pan_joint: 0.889544
  shoulder_lift_joint: -0.800224
  upperarm_roll_joint: -1.407761
  elbow_flex_joint: -1.702939
  forearm_roll_joint: 0.816628
  wrist_flex_joint: 1.359834
  wrist_roll_joint: 1.552863
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
