# shelf class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 13); see manifest.yaml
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
  left_s0: -0.503731
  left_s1: -0.13175
  left_e0: -1.389788
  left_e1: 1.509918
  left_w0: -0.008303
  left_w1: -0.904093
  left_w2: 1.35257
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
