# tall class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: baxter-tall-0012
robot: ../../../../robots/baxter_left.yaml
scene: scene0012.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.721454
  left_s1: -0.39984
  left_e0: 0.355158
  left_e1: 1.87923
  left_w0: 0.3223
  left_w1: -1.569018
  left_w2: -0.345064
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
