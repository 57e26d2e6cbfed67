# narrow class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 28); see manifest.yaml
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
  left_s0: -0.49459
  left_s1: -0.218948
  left_e0: -0.942344
  left_e1: 1.018823
  left_w0: 1.010303
  left_w1: -0.384131
  left_w2: 0.008249
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
