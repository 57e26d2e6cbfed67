# narrow class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: baxter-narrow-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.498052
  left_s1: -0.708132
  left_e0: -0.657695
  left_e1: 1.962681
  left_w0: 0.178505
  left_w1: -1.062089
  left_w2: 0.401681
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
