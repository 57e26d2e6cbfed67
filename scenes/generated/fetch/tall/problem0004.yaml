# tall class, instance 4 for fetch: made by `hyperplan problems generate` (seed 0, attempt 7); see manifest.yaml
id: fetch-tall-0004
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
  torso_lift_joint: 0.205901
  shoulder_pan_joint: 1.113394
  shoulder_lift_joint: -0.962067
  upperarm_roll_joint: 1.74078
  elbow_flex_joint: 1.091083
  forearm_roll_joint: -2.037654
  wrist_flex_joint: 1.171808
  wrist_roll_joint: 1.042541
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
