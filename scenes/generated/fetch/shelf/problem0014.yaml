# shelf class, instance 14 for fetch: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: fetch-shelf-0014
robot: ../../../../robots/fetch.yaml
scene: scene0014.yaml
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
  torso_lift_joint: 0.02317
  shoulder_pan_joint: 1.470992
  shoulder_lift_joint: -0.92858
  upperarm_roll_joint: 1.333318
  elbow_flex_joint: 1.218323
  forearm_roll_joint: -2.165044
  wrist_flex_joint: 1.33694
  wrist_roll_joint: 1.422018
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
