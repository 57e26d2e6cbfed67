# box class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 228); see manifest.yaml
id: baxter-box-0008
robot: ../../../../robots/baxter_right.yaml
scene: scene0008.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.064297
  right_s1: -0.184539
  right_e0: -0.134402
  right_e1: 0.875058
  right_w0: -2.97113
  right_w1: -0.889072
  right_w2: -3.051623
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
