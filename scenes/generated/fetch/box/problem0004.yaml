# box class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 6); see manifest.yaml
id: fetch-box-0004
robot: ../../../../robots/fetch.yaml
scene: scene0004.yaml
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
  torso_lift_joint: 0.384164
  shoulder_pan_joint: 0.335623
  shoulder_lift_joint: 0.14355
  upperarm_roll_joint: -1.986138
  elbow_flex_joint: 0.572398
  forearm_roll_joint: 1.9988
  wrist_flex_joint: 1.667199
  wrist_roll_joint: -0.583177
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
