# shelf class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
id: baxter-shelf-0019
robot: ../../../../robots/baxter_left.yaml
scene: scene0019.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.692356
  left_s1: -0.510019
  left_e0: 1.430828
  left_e1: 1.384878
  left_w0: 0.588755
  left_w1: 0.441802
  left_w2: -1.639651
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
