# shelf class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 35); see manifest.yaml
id: baxter-shelf-0017
robot: ../../../../robots/baxter_left.yaml
scene: scene0017.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.663749
  left_s1: 0.589264
  left_e0: -3.039727
  left_e1: 1.411542
  left_w0: -2.197026
  left_w1: 1.145466
  left_w2: -0.644012
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
