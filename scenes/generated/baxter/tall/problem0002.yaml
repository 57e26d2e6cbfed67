# tall class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
id: baxter-tall-0002
robot: ../../../../robots/baxter_left.yaml
scene: scene0002.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.701446
  left_s1: -0.004748
  left_e0: -0.12805
  left_e1: 0.564647
  left_w0: -0.595557
  left_w1: -0.701204
  left_w2: 0.615259
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
