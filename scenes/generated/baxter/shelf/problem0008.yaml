# shelf class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: baxter-shelf-0008
robot: ../../../../robots/baxter_left.yaml
scene: scene0008.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.255921
  left_s1: -1.046394
  left_e0: -1.851756
  left_e1: 1.956945
  left_w0: -1.039686
  left_w1: -1.48069
  left_w2: 1.371266
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
