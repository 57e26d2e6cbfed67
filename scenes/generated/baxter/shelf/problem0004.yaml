# shelf class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 11); see manifest.yaml
id: baxter-shelf-0004
robot: ../../../../robots/baxter_left.yaml
scene: scene0004.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.877298
  left_s1: -0.587489
  left_e0: 1.116085
  left_e1: 2.514334
  left_w0: -3.0564
  left_w1: 1.622596
  left_w2: 2.297235
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
