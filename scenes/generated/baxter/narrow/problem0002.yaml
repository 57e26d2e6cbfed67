# narrow class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 5); see manifest.yaml
id: baxter-narrow-0002
robot: ../../../../robots/baxter_left.yaml
scene: scene0002.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.039177
  left_s1: 0.584092
  left_e0: -0.368728
  left_e1: 0.955589
  left_w0: -2.559405
  left_w1: 1.400216
  left_w2: -2.887023
description: 'narrow: grasp Can2 (start: home; goal: IK of the grasp pose)'
