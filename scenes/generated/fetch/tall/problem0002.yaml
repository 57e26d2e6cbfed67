# tall class, instance 2 for fetch: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
id: fetch-tall-0002
robot: ../../../../robots/fetch.yaml
scene: scene0002.yaml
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
  torso_lift_joint: 0.187871
  shoulder_pan_joint: 1.057627
  shoulder_lift_joint: -0.674024
  upperarm_roll_joint: -1.452925
  elbow_flex_joint: 1.743467
  forearm_roll_joint: -0.573492
  wrist_flex_joint: -1.176646
  wrist_roll_joint: 1.354952
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
