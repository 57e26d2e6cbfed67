# tall class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 43); see manifest.yaml
id: baxter-tall-0019
robot: ../../../../robots/baxter_left.yaml
scene: scene0019.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.008301
  left_s1: 0.485631
  left_e0: 0.002107
  left_e1: 0.621502
  left_w0: -0.424727
  left_w1: -1.142591
  left_w2: 0.183621
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
