# narrow class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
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
  left_s0: -1.060249
  left_s1: 0.03384
  left_e0: 2.729586
  left_e1: 1.488731
  left_w0: -3.058274
  left_w1: 1.416291
  left_w2: 0.40039
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
