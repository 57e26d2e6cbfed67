# tall class, instance 4 for baxter: made by `hyperplan problems generate` (seed 0, attempt 7); see manifest.yaml
id: baxter-tall-0004
robot: ../../../../robots/baxter_left.yaml
scene: scene0004.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.441604
  left_s1: -0.585583
  left_e0: 1.247825
  left_e1: 1.857931
  left_w0: -2.662872
  left_w1: 1.473748
  left_w2: 1.995598
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
