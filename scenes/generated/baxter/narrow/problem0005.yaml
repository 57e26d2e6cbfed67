# narrow class, instance 5 for baxter: made by `hyperplan problems generate` (seed 0, attempt 14); see manifest.yaml
id: baxter-narrow-0005
robot: ../../../../robots/baxter_left.yaml
scene: scene0005.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.712846
  left_s1: 0.415709
  left_e0: -1.462853
  left_e1: 2.104252
  left_w0: -2.841075
  left_w1: 0.827332
  left_w2: -1.406372
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
