# table class, instance 12 for baxter: made by `hyperplan problems generate` (seed 0, attempt 98); see manifest.yaml
id: baxter-table-0012
robot: ../../../../robots/baxter_left.yaml
scene: scene0012.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.873831
  left_s1: -0.608937
  left_e0: -0.786945
  left_e1: 1.528594
  left_w0: -0.498158
  left_w1: -1.153318
  left_w2: 0.919073
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
