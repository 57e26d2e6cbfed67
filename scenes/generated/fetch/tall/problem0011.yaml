# tall class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: fetch-tall-0011
robot: ../../../../robots/fetch.yaml
scene: scene0011.yaml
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
  torso_lift_joint: 0.370675
  shoulder_pan_joint: 0.637467
  shoulder_lift_joint: -0.898052
  upperarm_roll_joint: 1.915074
  elbow_flex_joint: 1.841131
  forearm_roll_joint: 0.941016
  wrist_flex_joint: -1.125736
  wrist_roll_joint: -1.563942
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
