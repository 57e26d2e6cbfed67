# narrow class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: baxter-narrow-0006
robot: ../../../../robots/baxter_left.yaml
scene: scene0006.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.35453
  left_s1: -0.523653
  left_e0: -2.29934
  left_e1: 1.816373
  left_w0: -1.253326
  left_w1: -0.807579
  left_w2: 2.221461
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
