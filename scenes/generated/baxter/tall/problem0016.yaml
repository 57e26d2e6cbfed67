# tall class, instance 16 for baxter: made by `hyperplan problems generate` (seed 0, attempt 39); see manifest.yaml
id: baxter-tall-0016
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
  left_s0: -0.284161
  left_s1: 0.506703
  left_e0: -0.323896
  left_e1: 0.664784
  left_w0: -0.213631
  left_w1: -1.262704
  left_w2: 0.354192
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
