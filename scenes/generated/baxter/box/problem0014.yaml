# box class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 446); see manifest.yaml
id: baxter-box-0014
robot: ../../../../robots/baxter_right.yaml
scene: scene0014.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.008351
  right_s1: 0.045512
  right_e0: -0.059336
  right_e1: 0.36074
  right_w0: 0.064515
  right_w1: 1.165221
  right_w2: 0.127263
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
