# narrow class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 40); see manifest.yaml
id: baxter-narrow-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.935899
  left_s1: 0.982035
  left_e0: -1.317111
  left_e1: 1.58716
  left_w0: 1.021491
  left_w1: -1.388701
  left_w2: 1.442585
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
