# narrow class, instance 1 for baxter: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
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
  left_s0: -1.103005
  left_s1: 0.281631
  left_e0: 0.276629
  left_e1: 0.265941
  left_w0: -1.440576
  left_w1: -0.948718
  left_w2: 0.89077
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
