# box class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 161); see manifest.yaml
id: baxter-box-0005
robot: ../../../../robots/baxter_right.yaml
scene: scene0005.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.706033
  right_s1: 0.496164
  right_e0: -1.619433
  right_e1: 0.613947
  right_w0: 1.909265
  right_w1: 1.197714
  right_w2: -0.271322
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
