# narrow class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 3); see manifest.yaml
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
  left_s0: -1.103005
  left_s1: 0.281633
  left_e0: 0.276632
  left_e1: 0.265939
  left_w0: -1.440579
  left_w1: -0.948718
  left_w2: 0.890772
description: 'narrow: grasp Can4 (start: home; goal: IK of the grasp pose)'
