# narrow class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-narrow-0011
robot: ../../../../robots/baxter_left.yaml
scene: scene0011.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.385307
  left_s1: 0.938471
  left_e0: 1.839197
  left_e1: 1.983879
  left_w0: 2.471808
  left_w1: 1.210482
  left_w2: 1.047844
description: 'narrow: grasp Can6 (start: home; goal: IK of the grasp pose)'
