# narrow class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
id: baxter-narrow-0020
robot: ../../../../robots/baxter_left.yaml
scene: scene0020.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.332707
  left_s1: -0.14336
  left_e0: -0.387794
  left_e1: 1.74733
  left_w0: 2.690117
  left_w1: 1.764146
  left_w2: -2.807483
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
