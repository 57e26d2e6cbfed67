# box class, instance 7 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-box-0007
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
  torso_lift_joint: 0.285524
  shoulder_pan_joint: 1.392376
  shoulder_lift_joint: -0.33805
  upperarm_roll_joint: -2.419803
  elbow_flex_joint: -0.550094
  forearm_roll_joint: -0.676178
  wrist_flex_joint: -1.482621
  wrist_roll_joint: -2.911837
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
