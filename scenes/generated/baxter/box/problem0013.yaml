# box class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 374); see manifest.yaml
id: baxter-box-0013
robot: ../../../../robots/baxter_right.yaml
scene: scene0013.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.500926
  right_s1: -0.089755
  right_e0: 0.558032
  right_e1: 0.790874
  right_w0: -0.67575
  right_w1: 1.003146
  right_w2: 0.196144
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
