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
  left_s0: -1.700775
  left_s1: -0.004409
  left_e0: -0.130043
  left_e1: 0.564192
  left_w0: -0.594115
  left_w1: -0.701334
  left_w2: 0.616058
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
