# shelf class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 75); see manifest.yaml
id: fetch-shelf-0019
robot: ../../../../robots/fetch.yaml
scene: scene0019.yaml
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
  torso_lift_joint: 0.269471
  shoulder_pan_joint: -0.864942
  shoulder_lift_joint: 1.479195
  upperarm_roll_joint: -1.393299
  elbow_flex_joint: -2.227534
  forearm_roll_joint: -0.968129
  wrist_flex_joint: 1.036529
  wrist_roll_joint: 0.76514
description: 'shelf: grasp Can1 (start: home; goal: IK of the grasp pose)'
