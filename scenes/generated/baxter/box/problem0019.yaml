# box class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 523); see manifest.yaml
id: baxter-box-0019
robot: ../../../../robots/baxter_right.yaml
scene: scene0019.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.669864
  right_s1: 0.111458
  right_e0: -0.516503
  right_e1: 0.410744
  right_w0: 0.580748
  right_w1: 1.107358
  right_w2: 0.077549
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
