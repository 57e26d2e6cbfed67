# shelf class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: baxter-shelf-0011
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
  left_s0: -1.393984
  left_s1: -0.384709
  left_e0: 2.220632
  left_e1: 1.886052
  left_w0: 1.589268
  left_w1: -0.508589
  left_w2: -2.598293
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
