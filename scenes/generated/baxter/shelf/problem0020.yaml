# shelf class, instance 20 for baxter: made by `hyperplan problems generate` (seed 0, attempt 40); see manifest.yaml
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
  left_s0: -0.898187
  left_s1: 0.399059
  left_e0: 0.858398
  left_e1: 2.002489
  left_w0: -1.026725
  left_w1: -0.935367
  left_w2: -1.072758
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
