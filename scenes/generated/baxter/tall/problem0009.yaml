# tall class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: baxter-tall-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.226109
  left_s1: -0.014547
  left_e0: 0.842441
  left_e1: 2.00876
  left_w0: 2.977891
  left_w1: 1.802839
  left_w2: 2.246815
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
