# shelf class, instance 3 for baxter: made by `hyperplan problems generate` (seed 0, attempt 8); see manifest.yaml
id: baxter-shelf-0003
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
  left_s0: -0.888509
  left_s1: 0.31804
  left_e0: -1.380662
  left_e1: 0.920092
  left_w0: -2.859836
  left_w1: 1.211494
  left_w2: -1.93362
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
