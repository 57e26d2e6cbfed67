# tall class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: baxter-tall-0011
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
  left_s0: -0.66642
  left_s1: -0.429887
  left_e0: 0.168536
  left_e1: 1.797806
  left_w0: -3.049802
  left_w1: 1.37722
  left_w2: 2.970184
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
