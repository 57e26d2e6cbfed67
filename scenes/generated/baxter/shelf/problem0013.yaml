# shelf class, instance 13 for baxter: made by `hyperplan problems generate` (seed 0, attempt 30); see manifest.yaml
id: baxter-shelf-0013
robot: ../../../../robots/baxter_left.yaml
scene: scene0013.yaml
start:
  left_s0: -0.00345
  left_s1: 0.01189
  left_e0: 0.00422
  left_e1: 1.39861
  left_w0: 0.01457
  left_w1: 0.23892
  left_w2: 0.00077
goal:
  left_s0: -0.461674
  left_s1: -0.643615
  left_e0: -0.834279
  left_e1: 2.021779
  left_w0: -3.058419
  left_w1: 1.127207
  left_w2: -2.540994
description: 'shelf: grasp Can3 (start: home; goal: IK of the grasp pose)'
