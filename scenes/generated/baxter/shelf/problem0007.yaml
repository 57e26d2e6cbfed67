# shelf class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: baxter-shelf-0007
robot: ../../../../robots/baxter_left.yaml
scene: scene0007.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.949201
  left_s1: -0.460705
  left_e0: -1.663217
  left_e1: 0.788202
  left_w0: -0.405457
  left_w1: -1.269373
  left_w2: 1.971068
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
