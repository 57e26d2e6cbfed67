# tall class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: fetch-tall-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.384772
  shoulder_pan_joint: 0.414128
  shoulder_lift_joint: 0.971065
  upperarm_roll_joint: 1.687804
  elbow_flex_joint: 1.301417
  forearm_roll_joint: 2.045682
  wrist_flex_joint: 0.889287
  wrist_roll_joint: 1.773272
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
