# table class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 215); see manifest.yaml
id: baxter-table-0016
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
  left_s0: -0.57653
  left_s1: -0.348734
  left_e0: -0.971957
  left_e1: 1.188297
  left_w0: 2.870186
  left_w1: 0.901701
  left_w2: -2.053269
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
