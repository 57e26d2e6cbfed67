# table class, instance 6 for baxter: made by `hyperplan problems generate` (seed 0, attempt 101); see manifest.yaml
id: baxter-table-0006
robot: ../../../../robots/baxter_left.yaml
scene: scene0006.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -1.270768
  left_s1: -0.15551
  left_e0: -1.024271
  left_e1: 0.460852
  left_w0: -0.424929
  left_w1: -0.590186
  left_w2: 1.409069
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
