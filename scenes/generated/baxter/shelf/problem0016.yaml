# shelf class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 34); see manifest.yaml
id: baxter-shelf-0016
robot: ../../../../robots/baxter_left.yaml
scene: scene0016.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.478282
  left_s1: 0.224342
  left_e0: 1.432514
  left_e1: 1.964951
  left_w0: -1.070042
  left_w1: -0.053358
  left_w2: -0.760174
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
