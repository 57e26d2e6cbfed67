# tall class, instance 10 for baxter: made by `hyperplan problems generate` (seed 0, attempt 26); see manifest.yaml
id: baxter-tall-0010
robot: ../../../../robots/baxter_left.yaml
scene: scene0010.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.317519
  left_s1: 0.674023
  left_e0: 0.027329
  left_e1: 0.212722
  left_w0: -2.850978
  left_w1: 0.90522
  left_w2: 2.938756
description: 'tall: grasp Can6 (start: home; goal: IK of the grasp pose)'
