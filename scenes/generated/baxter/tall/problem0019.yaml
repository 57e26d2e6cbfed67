# tall class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 47); see manifest.yaml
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
  left_s0: 0.480451
  left_s1: 0.67444
  left_e0: 1.441392
  left_e1: 1.580262
  left_w0: 2.456812
  left_w1: 1.512967
  left_w2: 1.665974
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
