# shelf class, instance 9 for baxter: made by `hyperplan problems generate` (seed 0, attempt 17); see manifest.yaml
id: baxter-shelf-0009
robot: ../../../../robots/baxter_left.yaml
scene: scene0009.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.956776
  left_s1: -0.199015
  left_e0: -2.023898
  left_e1: 1.281221
  left_w0: 2.959844
  left_w1: 1.373555
  left_w2: -1.073615
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
