# table class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
id: fetch-table-0013
robot: ../../../../robots/fetch.yaml
scene: scene0013.yaml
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
  torso_lift_joint: 0.05793
  shoulder_pan_joint: -1.044765
  shoulder_lift_joint: 0.810179
  upperarm_roll_joint: -1.327093
  elbow_flex_joint: -2.117173
  forearm_roll_joint: -0.538092
  wrist_flex_joint: 1.353643
  wrist_roll_joint: 1.01102
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
