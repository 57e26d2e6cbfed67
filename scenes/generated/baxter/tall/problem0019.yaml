# tall class, instance 19 for baxter: made by `hyperplan problems generate` (seed 0, attempt 40); see manifest.yaml
id: baxter-tall-0019
robot: ../../../../robots/baxter_left.yaml
scene: scene0019.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.332696
  left_s1: -0.161909
  left_e0: -1.589915
  left_e1: 2.20686
  left_w0: 3.013588
  left_w1: 1.401549
  left_w2: -1.652638
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
