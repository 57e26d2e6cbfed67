# box class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 182); see manifest.yaml
id: baxter-box-0007
robot: ../../../../robots/baxter_right.yaml
scene: scene0007.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.097115
  right_s1: -0.178974
  right_e0: -0.277087
  right_e1: 0.823545
  right_w0: 0.334761
  right_w1: 0.960241
  right_w2: -0.127221
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
