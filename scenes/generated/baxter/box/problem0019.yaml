# box class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 461); see manifest.yaml
id: baxter-box-0019
robot: ../../../../robots/baxter_right.yaml
scene: scene0019.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.068114
  right_s1: -0.098829
  right_e0: 0.055638
  right_e1: 0.936238
  right_w0: 3.058998
  right_w1: -0.735238
  right_w2: -3.048941
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
