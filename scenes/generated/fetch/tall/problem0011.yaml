# tall class, instance 11 for fetch: made by `hyperplan problems generate` (seed 0, attempt 55); see manifest.yaml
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
  torso_lift_joint: 0.188598
  shoulder_pan_joint: -1.211662
  shoulder_lift_joint: -0.957241
  upperarm_roll_joint: 1.57645
  elbow_flex_joint: -0.87547
  forearm_roll_joint: -1.246821
  wrist_flex_joint: 0.985754
  wrist_roll_joint: -0.895307
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
