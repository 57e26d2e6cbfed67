# narrow class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 81); see manifest.yaml
id: baxter-narrow-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.133662
  left_s1: 0.074337
  left_e0: -1.394915
  left_e1: 0.849927
  left_w0: 0.299022
  left_w1: -0.479957
  left_w2: 1.170105
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
