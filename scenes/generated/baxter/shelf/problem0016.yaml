# shelf class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: baxter-shelf-0016
robot: ../../../../robots/baxter_left.yaml
scene: scene0016.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.932084
  left_s1: 0.037819
  left_e0: -2.834715
  left_e1: 1.579212
  left_w0: -2.896275
  left_w1: 1.617372
  left_w2: -0.304761
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
