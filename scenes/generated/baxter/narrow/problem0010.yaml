# narrow class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: baxter-narrow-0010
robot: ../../../../robots/baxter_left.yaml
scene: scene0010.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.063678
  left_s1: 0.690428
  left_e0: -0.593453
  left_e1: 0.861615
  left_w0: -2.182344
  left_w1: 1.2343
  left_w2: -2.834239
description: 'narrow: grasp Can2 (start: home; goal: IK of the grasp pose)'
