# tall class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
id: fetch-tall-0010
robot: ../../../../robots/fetch.yaml
scene: scene0010.yaml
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
  torso_lift_joint: 0.379385
  shoulder_pan_joint: 0.946089
  shoulder_lift_joint: -0.950115
  upperarm_roll_joint: 1.544062
  elbow_flex_joint: -1.673112
  forearm_roll_joint: 2.242875
  wrist_flex_joint: -0.935281
  wrist_roll_joint: 1.486671
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
