# shelf class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: baxter-shelf-0019
robot: ../../../../robots/baxter_left.yaml
scene: scene0019.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.097633
  left_s1: 0.41286
  left_e0: -1.687116
  left_e1: 2.165649
  left_w0: -2.899776
  left_w1: 1.421887
  left_w2: -1.248873
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
