# box class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 492); see manifest.yaml
id: baxter-box-0018
robot: ../../../../robots/baxter_right.yaml
scene: scene0018.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.755919
  right_s1: 0.240148
  right_e0: -0.752973
  right_e1: 0.60493
  right_w0: -2.163885
  right_w1: -0.928931
  right_w2: 2.954458
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
