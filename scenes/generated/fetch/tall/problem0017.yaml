# tall class, instance 17 for fetch: made by `hyperplan problems generate` (seed 0, attempt 86); see manifest.yaml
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
  torso_lift_joint: 0.340252
  shoulder_pan_joint: -0.274927
  shoulder_lift_joint: -1.040027
  upperarm_roll_joint: 1.224927
  elbow_flex_joint: -1.766626
  forearm_roll_joint: -1.074862
  wrist_flex_joint: 0.894359
  wrist_roll_joint: -1.570131
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
