# table class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 99); see manifest.yaml
id: baxter-table-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.525441
  left_s1: -0.858812
  left_e0: -0.963893
  left_e1: 1.515654
  left_w0: -0.749267
  left_w1: -1.019777
  left_w2: 1.172653
description: 'table: grasp Can1 (start: home; goal: IK of the grasp pose)'
