# narrow class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: baxter-narrow-0011
robot: ../../../../robots/baxter_left.yaml
scene: scene0011.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.458228
  left_s1: 0.829701
  left_e0: 1.133891
  left_e1: 1.662637
  left_w0: 0.587215
  left_w1: 0.219391
  left_w2: -3.053791
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
