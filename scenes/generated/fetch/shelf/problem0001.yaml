# shelf class, instance 1 for fetch: made by `hyperplan problems generate` (seed 0, attempt 0); see manifest.yaml
id: fetch-shelf-0001
robot: ../../../../robots/fetch.yaml
scene: scene0001.yaml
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
  torso_lift_joint: 0.247183
  shoulder_pan_joint: 1.095195
  shoulder_lift_joint: 1.507795
  upperarm_roll_joint: 2.136597
  elbow_flex_joint: 1.791686
  forearm_roll_joint: 1.857631
  wrist_flex_joint: 0.846854
  wrist_roll_joint: 1.228323
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
