# narrow class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: baxter-narrow-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.060543
  left_s1: 0.033686
  left_e0: 2.729236
  left_e1: 1.488703
  left_w0: -3.057965
  left_w1: 1.416261
  left_w2: 0.400704
description: 'narrow: grasp Can10 (start: home; goal: IK of the grasp pose)'
