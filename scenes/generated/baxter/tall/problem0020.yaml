# tall class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 45); see manifest.yaml
id: baxter-tall-0020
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
  left_s0: 1.317943
  left_s1: -1.384634
  left_e0: -0.028812
  left_e1: 2.366908
  left_w0: 0.767201
  left_w1: -1.119242
  left_w2: -0.391451
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
