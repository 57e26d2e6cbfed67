# narrow class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 58); see manifest.yaml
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
  left_s0: -1.293045
  left_s1: -0.319737
  left_e0: 2.339194
  left_e1: 1.684067
  left_w0: -2.354348
  left_w1: 1.243504
  left_w2: 0.856926
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
