# narrow class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 60); see manifest.yaml
id: baxter-narrow-0018
robot: ../../../../robots/baxter_left.yaml
scene: scene0018.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.38216
  left_s1: -0.937066
  left_e0: 0.185124
  left_e1: 1.242107
  left_w0: -1.177854
  left_w1: -0.559121
  left_w2: 0.990657
description: 'narrow: grasp Can8 (start: home; goal: IK of the grasp pose)'
