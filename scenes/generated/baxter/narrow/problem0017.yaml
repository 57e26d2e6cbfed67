# narrow class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
id: baxter-narrow-0017
robot: ../../../../robots/baxter_left.yaml
scene: scene0017.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.48128
  left_s1: -0.17732
  left_e0: -2.655368
  left_e1: 2.013105
  left_w0: 2.223887
  left_w1: 1.511653
  left_w2: -0.778114
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
