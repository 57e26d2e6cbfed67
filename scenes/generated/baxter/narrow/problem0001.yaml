# narrow class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 2); see manifest.yaml
id: baxter-narrow-0001
robot: ../../../../robots/baxter_left.yaml
scene: scene0001.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.269972
  left_s1: -0.674539
  left_e0: -0.435508
  left_e1: 1.656538
  left_w0: -0.248246
  left_w1: -1.022616
  left_w2: 0.475033
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
