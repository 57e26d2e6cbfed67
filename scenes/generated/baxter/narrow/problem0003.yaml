# narrow class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 7); see manifest.yaml
id: baxter-narrow-0003
robot: ../../../../robots/baxter_left.yaml
scene: scene0003.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.95809
  left_s1: 0.721756
  left_e0: -2.53475
  left_e1: 2.471578
  left_w0: -3.055666
  left_w1: 1.69175
  left_w2: -0.433699
description: 'narrow: grasp Can8 (start: home; goal: IK of the grasp pose)'
