# box class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 461); see manifest.yaml
id: baxter-box-0016
robot: ../../../../robots/baxter_right.yaml
scene: scene0016.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.083244
  right_s1: -0.097492
  right_e0: 0.083501
  right_e1: 0.935821
  right_w0: 3.017714
  right_w1: -0.736633
  right_w2: -3.030769
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
