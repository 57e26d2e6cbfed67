# table class, instance 8 for baxter: made by `hyperplan problems generate` (seed 0, attempt 120); see manifest.yaml
id: baxter-table-0008
robot: ../../../../robots/baxter_left.yaml
scene: scene0008.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.837643
  left_s1: -0.798111
  left_e0: -0.594319
  left_e1: 1.588164
  left_w0: 2.740548
  left_w1: 0.871057
  left_w2: -2.453033
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
