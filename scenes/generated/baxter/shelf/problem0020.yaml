# shelf class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 36); see manifest.yaml
id: baxter-shelf-0020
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
  left_s0: -1.601601
  left_s1: -0.188871
  left_e0: 0.351913
  left_e1: 1.213004
  left_w0: -0.890146
  left_w1: -0.944701
  left_w2: 0.175458
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
