# box class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 158); see manifest.yaml
id: baxter-box-0006
robot: ../../../../robots/baxter_right.yaml
scene: scene0006.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.930151
  right_s1: 0.07499
  right_e0: 0.206544
  right_e1: 0.608794
  right_w0: -0.263584
  right_w1: 0.90255
  right_w2: 0.253643
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
