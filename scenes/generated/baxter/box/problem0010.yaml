# box class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 285); see manifest.yaml
id: baxter-box-0010
robot: ../../../../robots/baxter_right.yaml
scene: scene0010.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -0.753191
  right_s1: 0.440016
  right_e0: -1.921765
  right_e1: 0.543095
  right_w0: 2.090783
  right_w1: 1.365442
  right_w2: -0.243896
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
