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
  left_s0: -0.09323
  left_s1: -0.609296
  left_e0: -0.751066
  left_e1: 1.875869
  left_w0: -0.329005
  left_w1: -1.351743
  left_w2: 0.704701
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
