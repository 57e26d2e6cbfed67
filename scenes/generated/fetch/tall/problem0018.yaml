# tall class, instance 18 for fetch: made by `hyperplan problems generate` (seed 0, attempt 89); see manifest.yaml
id: fetch-tall-0018
robot: ../../../../robots/fetch.yaml
scene: scene0018.yaml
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
  torso_lift_joint: 0.000181
  shoulder_pan_joint: -0.030723
  shoulder_lift_joint: -0.610673
  upperarm_roll_joint: 2.074359
  elbow_flex_joint: 1.487686
  forearm_roll_joint: -1.951978
  wrist_flex_joint: 0.758823
  wrist_roll_joint: 0.874011
description: 'tall: grasp Can7 (start: home; goal: IK of the grasp pose)'
