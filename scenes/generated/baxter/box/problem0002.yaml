# box class, instance 2 for baxter: made by `hyperplan problems generate` (seed 0, attempt 75); see manifest.yaml
id: baxter-box-0002
robot: ../../../../robots/baxter_right.yaml
scene: scene0002.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.862536
  right_s1: 0.331106
  right_e0: -0.095498
  right_e1: 0.213393
  right_w0: -3.036017
  right_w1: -1.021919
  right_w2: -2.977752
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
