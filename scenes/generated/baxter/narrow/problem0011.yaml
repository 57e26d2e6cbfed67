# narrow class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 73); see manifest.yaml
id: baxter-narrow-0011
robot: ../../../../robots/baxter_left.yaml
scene: scene0011.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.410648
  left_s1: 0.503067
  left_e0: -0.046989
  left_e1: 1.096225
  left_w0: 0.778269
  left_w1: -1.5625
  left_w2: 0.049639
description: 'narrow: grasp Can2 (start: home; goal: IK of the grasp pose)'
