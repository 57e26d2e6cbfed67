# tall class, instance 10 for fetch: made by `hyperplan problems generate` (seed 0, attempt 19); see manifest.yaml
id: fetch-tall-0010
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
  torso_lift_joint: 0.286791
  shoulder_pan_joint: -1.602746
  shoulder_lift_joint: 0.728417
  upperarm_roll_joint: -1.705167
  elbow_flex_joint: 1.382549
  forearm_roll_joint: -2.404609
  wrist_flex_joint: 1.612435
  wrist_roll_joint: -1.597194
description: 'tall: grasp Can4 (start: home; goal: IK of the grasp pose)'
