# box class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 109); see manifest.yaml
id: baxter-box-0003
robot: ../../../../robots/baxter_right.yaml
scene: scene0003.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.389293
  right_s1: 0.030839
  right_e0: -0.577464
  right_e1: 0.675894
  right_w0: 0.710598
  right_w1: 0.990872
  right_w2: -0.229488
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
