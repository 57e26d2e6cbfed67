# narrow class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 118); see manifest.yaml
id: baxter-narrow-0016
robot: ../../../../robots/baxter_left.yaml
scene: scene0016.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.571473
  left_s1: -0.824737
  left_e0: -0.073601
  left_e1: 1.932546
  left_w0: -2.300797
  left_w1: 1.211447
  left_w2: 2.836888
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
