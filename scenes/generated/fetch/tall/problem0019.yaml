# tall class, instance 19 for fetch: made by `hyperplan problems generate` (seed 0, attempt 90); see manifest.yaml
id: fetch-tall-0019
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
  torso_lift_joint: 0.016033
  shoulder_pan_joint: -1.038076
  shoulder_lift_joint: -1.099097
  upperarm_roll_joint: 0.379883
  elbow_flex_joint: 2.250983
  forearm_roll_joint: 0.324928
  wrist_flex_joint: -1.194509
  wrist_roll_joint: -0.300545
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
