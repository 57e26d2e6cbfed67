# box class, instance 16 for fetch: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
id: fetch-box-0016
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
  torso_lift_joint: 0.330098
  shoulder_pan_joint: 1.439091
  shoulder_lift_joint: 0.113805
  upperarm_roll_joint: -0.143732
  elbow_flex_joint: -0.093914
  forearm_roll_joint: 0.142827
  wrist_flex_joint: 1.549944
  wrist_roll_joint: 0.196583
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
