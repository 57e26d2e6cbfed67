# tall class, instance 7 for baxter: made by `hyperplan problems generate` (seed 0, attempt 15); see manifest.yaml
id: baxter-tall-0007
robot: ../../../../robots/baxter_left.yaml
scene: scene0007.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.571893
  left_s1: -1.159648
  left_e0: -0.711462
  left_e1: 2.161639
  left_w0: 2.312542
  left_w1: 1.304368
  left_w2: -2.481436
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
