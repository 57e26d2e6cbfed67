# narrow class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: baxter-narrow-0004
robot: ../../../../robots/baxter_left.yaml
scene: scene0004.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.697034
  left_s1: 0.385205
  left_e0: 2.64832
  left_e1: 1.171942
  left_w0: -1.896427
  left_w1: 0.767831
  left_w2: -0.509821
description: 'narrow: grasp Can8 (start: home; goal: IK of the grasp pose)'
