# narrow class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 48); see manifest.yaml
id: baxter-narrow-0014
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
  left_s0: 0.659465
  left_s1: 0.50255
  left_e0: -0.057075
  left_e1: 1.024729
  left_w0: 0.437688
  left_w1: -1.510818
  left_w2: 0.027157
description: 'narrow: grasp Can2 (start: home; goal: IK of the grasp pose)'
