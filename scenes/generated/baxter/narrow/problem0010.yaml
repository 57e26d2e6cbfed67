# narrow class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 21); see manifest.yaml
id: baxter-narrow-0010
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
  left_s0: -1.700471
  left_s1: 0.36056
  left_e0: 0.941634
  left_e1: 1.618823
  left_w0: 1.871799
  left_w1: 0.71802
  left_w2: 2.51537
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
