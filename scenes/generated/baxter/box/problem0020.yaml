# box class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 615); see manifest.yaml
id: baxter-box-0020
robot: ../../../../robots/baxter_right.yaml
scene: scene0020.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.021963
  right_s1: -0.139659
  right_e0: -0.20429
  right_e1: 0.973624
  right_w0: -2.842879
  right_w1: -0.753924
  right_w2: 3.012399
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
