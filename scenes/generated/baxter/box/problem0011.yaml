# box class, instance 11 for baxter: made by `hyperplan problems generate` (seed 0, attempt 351); see manifest.yaml
id: baxter-box-0011
robot: ../../../../robots/baxter_right.yaml
scene: scene0011.yaml
start:
  right_s0: 0.00115
  right_s1: 0.01457
  right_e0: 0.0023
  right_e1: 1.41586
  right_w0: -0.00115
  right_w1: 0.2531
  right_w2: -0.18868
goal:
  right_s0: -1.012298
  right_s1: 0.49649
  right_e0: -1.700683
  right_e1: -0.038364
  right_w0: -1.461661
  right_w1: -1.069731
  right_w2: -2.956401
description: 'box: grasp Can1 (start: home; goal: IK of the grasp pose)'
