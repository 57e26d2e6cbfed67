# tall class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 5); see manifest.yaml
id: baxter-tall-0003
robot: ../../../../robots/baxter_left.yaml
scene: scene0003.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.215092
  left_s1: -0.195507
  left_e0: 0.022952
  left_e1: 0.997259
  left_w0: -0.950035
  left_w1: -1.038888
  left_w2: 0.585354
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
