# shelf class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
id: baxter-shelf-0001
robot: ../../../../robots/baxter_left.yaml
scene: scene0001.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.093256
  left_s1: -0.609308
  left_e0: -0.751034
  left_e1: 1.87587
  left_w0: -0.329018
  left_w1: -1.35175
  left_w2: 0.704676
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
