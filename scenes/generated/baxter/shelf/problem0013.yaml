# shelf class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-shelf-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.808891
  left_s1: 0.452638
  left_e0: 2.750893
  left_e1: 1.778864
  left_w0: 0.73303
  left_w1: -1.136281
  left_w2: -3.058368
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
