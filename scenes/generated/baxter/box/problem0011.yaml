# box class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 275); see manifest.yaml
id: baxter-box-0011
robot: ../../../../robots/baxter_right.yaml
scene: scene0011.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.681444
  right_s1: 0.142675
  right_e0: -0.108234
  right_e1: 0.21325
  right_w0: -3.027324
  right_w1: -1.215912
  right_w2: -2.893097
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
