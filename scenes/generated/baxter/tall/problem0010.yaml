# tall class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 25); see manifest.yaml
id: baxter-tall-0010
robot: ../../../../robots/baxter_left.yaml
scene: scene0010.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.225588
  left_s1: -0.013855
  left_e0: 0.842938
  left_e1: 2.008675
  left_w0: 2.977129
  left_w1: 1.802693
  left_w2: 2.245997
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
