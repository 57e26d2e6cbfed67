# box class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 173); see manifest.yaml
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
  right_s0: -1.701679
  right_s1: 0.585014
  right_e0: 2.331921
  right_e1: 0.342276
  right_w0: 0.688439
  right_w1: -1.229643
  right_w2: -3.059
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
