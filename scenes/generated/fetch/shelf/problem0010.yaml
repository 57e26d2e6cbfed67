# shelf class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 16); see manifest.yaml
id: fetch-shelf-0010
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
  torso_lift_joint: 0.177038
  shoulder_pan_joint: 0.233819
  shoulder_lift_joint: -1.034146
  upperarm_roll_joint: -0.991822
  elbow_flex_joint: 1.115744
  forearm_roll_joint: -0.811928
  wrist_flex_joint: 0.392696
  wrist_roll_joint: 1.234038
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
