# shelf class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-shelf-0012
robot: ../../../../robots/baxter_left.yaml
scene: scene0012.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.808718
  left_s1: 0.452712
  left_e0: 2.751107
  left_e1: 1.778877
  left_w0: 0.732948
  left_w1: -1.136398
  left_w2: -3.058505
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
