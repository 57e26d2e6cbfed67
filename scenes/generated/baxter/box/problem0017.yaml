# box class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 474); see manifest.yaml
id: baxter-box-0017
robot: ../../../../robots/baxter_right.yaml
scene: scene0017.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.582041
  right_s1: -0.036081
  right_e0: 0.618247
  right_e1: 0.709624
  right_w0: -0.734598
  right_w1: 1.04346
  right_w2: 0.210214
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
