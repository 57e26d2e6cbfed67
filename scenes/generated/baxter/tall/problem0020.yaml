# tall class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 50); see manifest.yaml
id: baxter-tall-0020
robot: ../../../../robots/baxter_left.yaml
scene: scene0020.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.989701
  left_s1: 0.620884
  left_e0: -2.887771
  left_e1: 1.188329
  left_w0: -2.352315
  left_w1: 0.859741
  left_w2: -0.826478
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
