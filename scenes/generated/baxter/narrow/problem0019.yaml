# narrow class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 131); see manifest.yaml
id: baxter-narrow-0019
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
  left_s0: -0.858983
  left_s1: -0.082596
  left_e0: -1.161725
  left_e1: 0.985465
  left_w0: 0.382175
  left_w1: -0.438102
  left_w2: 0.834671
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
