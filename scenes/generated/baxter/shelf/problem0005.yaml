# shelf class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 12); see manifest.yaml
id: baxter-shelf-0005
robot: ../../../../robots/baxter_left.yaml
scene: scene0005.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.911036
  left_s1: 0.733345
  left_e0: 1.272417
  left_e1: 2.37192
  left_w0: 2.738447
  left_w1: 0.838823
  left_w2: 1.113997
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
