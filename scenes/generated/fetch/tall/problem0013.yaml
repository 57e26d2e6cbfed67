# tall class, instance 13 for fetch: made by `hyperplan problems generate` (seed 0, attempt 74); see manifest.yaml
id: fetch-tall-0013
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
  torso_lift_joint: 0.253923
  shoulder_pan_joint: -0.628079
  shoulder_lift_joint: -0.939334
  upperarm_roll_joint: -1.528532
  elbow_flex_joint: 1.11957
  forearm_roll_joint: 1.903048
  wrist_flex_joint: 0.804672
  wrist_roll_joint: -1.095836
description: 'tall: grasp Can1 (start: home; goal: IK of the grasp pose)'
