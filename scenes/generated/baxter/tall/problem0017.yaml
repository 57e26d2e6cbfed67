# tall class, instance 17 for baxter: made by `hyperplan problems generate` (seed 0, attempt 40); see manifest.yaml
id: baxter-tall-0017
robot: ../../../../robots/baxter_left.yaml
scene: scene0017.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 1.332887
  left_s1: -0.222691
  left_e0: -1.566352
  left_e1: 2.206727
  left_w0: 2.988232
  left_w1: 1.393948
  left_w2: -1.70802
description: 'tall: grasp Can3 (start: home; goal: IK of the grasp pose)'
