# tall class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: baxter-tall-0005
robot: ../../../../robots/baxter_left.yaml
scene: scene0005.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.304197
  left_s1: 1.046402
  left_e0: 2.676808
  left_e1: 1.129228
  left_w0: 1.636425
  left_w1: -0.213547
  left_w2: 1.735331
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
