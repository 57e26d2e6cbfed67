# tall class, instance 9 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-tall-0009
robot: ../../../../robots/fetch.yaml
scene: scene0009.yaml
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
  torso_lift_joint: 0.370676
  shoulder_pan_joint: 0.637474
  shoulder_lift_joint: -0.898033
  upperarm_roll_joint: 1.915084
  elbow_flex_joint: 1.841135
  forearm_roll_joint: 0.941006
  wrist_flex_joint: -1.125755
  wrist_roll_joint: -1.563953
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
