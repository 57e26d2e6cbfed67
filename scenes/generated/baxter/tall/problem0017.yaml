# tall class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 37); see manifest.yaml
id: baxter-tall-0017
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
  left_s0: -0.819677
  left_s1: 0.541339
  left_e0: 0.372212
  left_e1: 0.559778
  left_w0: -0.482546
  left_w1: -1.043145
  left_w2: -0.089261
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
