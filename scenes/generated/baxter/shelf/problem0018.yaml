# shelf class, instance 18 for baxter: made by `hyperplan problems generate` (seed 0, attempt 36); see manifest.yaml
id: baxter-shelf-0018
robot: ../../../../robots/baxter_left.yaml
scene: scene0018.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.601603
  left_s1: -0.18887
  left_e0: 0.351917
  left_e1: 1.213003
  left_w0: -0.890149
  left_w1: -0.944699
  left_w2: 0.175457
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
