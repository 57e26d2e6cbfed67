# shelf class, instance 15 for baxter: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: baxter-shelf-0015
robot: ../../../../robots/baxter_left.yaml
scene: scene0015.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.171587
  left_s1: -0.700534
  left_e0: 1.459044
  left_e1: 2.386634
  left_w0: 2.854312
  left_w1: 0.739466
  left_w2: 2.471485
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
