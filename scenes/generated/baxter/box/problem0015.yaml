# box class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 458); see manifest.yaml
id: baxter-box-0015
robot: ../../../../robots/baxter_right.yaml
scene: scene0015.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.764112
  right_s1: -0.101482
  right_e0: -0.65557
  right_e1: 1.019987
  right_w0: -2.259349
  right_w1: -0.903373
  right_w2: 2.766279
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
