# narrow class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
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
  left_s0: -1.274094
  left_s1: 0.294395
  left_e0: -0.788089
  left_e1: 0.43646
  left_w0: -0.325029
  left_w1: -1.148013
  left_w2: 0.925819
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
