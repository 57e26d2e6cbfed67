# shelf class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 32); see manifest.yaml
id: baxter-shelf-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.935822
  left_s1: 0.039191
  left_e0: -2.838649
  left_e1: 1.579433
  left_w0: -2.892161
  left_w1: 1.616469
  left_w2: -0.301041
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
