# box class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 128); see manifest.yaml
id: baxter-box-0004
robot: ../../../../robots/baxter_right.yaml
scene: scene0004.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.732469
  right_s1: 0.246516
  right_e0: -0.001761
  right_e1: 0.160422
  right_w0: 0.001859
  right_w1: 1.158433
  right_w2: 0.285098
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
