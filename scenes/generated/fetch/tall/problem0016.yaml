# tall class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 83); see manifest.yaml
id: fetch-tall-0016
robot: ../../../../robots/fetch.yaml
scene: scene0016.yaml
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
  torso_lift_joint: 0.179048
  shoulder_pan_joint: -0.057965
  shoulder_lift_joint: -0.565152
  upperarm_roll_joint: 1.486869
  elbow_flex_joint: -1.838356
  forearm_roll_joint: -0.574174
  wrist_flex_joint: 1.675337
  wrist_roll_joint: -1.644577
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
