# shelf class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: baxter-shelf-0010
robot: ../../../../robots/baxter_left.yaml
scene: scene0010.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.073206
  left_s1: 1.046184
  left_e0: -1.652689
  left_e1: 1.697326
  left_w0: -2.159918
  left_w1: 1.194922
  left_w2: -1.408976
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
