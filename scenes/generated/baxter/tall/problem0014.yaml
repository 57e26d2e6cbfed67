# tall class, instance 14 for baxter: made by `hyperplan problems generate` (seed 0, attempt 33); see manifest.yaml
id: baxter-tall-0014
robot: ../../../../robots/baxter_left.yaml
scene: scene0014.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: 0.721456
  left_s1: -0.399841
  left_e0: 0.355155
  left_e1: 1.87923
  left_w0: 0.322302
  left_w1: -1.569017
  left_w2: -0.345062
description: 'tall: grasp Can9 (start: home; goal: IK of the grasp pose)'
