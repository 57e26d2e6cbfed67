# narrow class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 77); see manifest.yaml
id: baxter-narrow-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.986141
  left_s1: -0.911386
  left_e0: -0.681882
  left_e1: 1.366888
  left_w0: -1.075933
  left_w1: -1.334853
  left_w2: 1.2509
description: 'narrow: grasp Can8 (start: home; goal: IK of the grasp pose)'
