# baxter_left, baxter_table scene; goal: grasp of Can1 (offset [-0.2, 0, 0.025], quat [0, 0, 0, 1], end-effector offset ([0, 0, -0.25], [0, -0.707, 0, 0.707])),
# found by hyperplan.problems.ik.solve_ik (seed 0); start: home.
id: baxter_table
robot: ../../robots/baxter_left.yaml
scene: ../baxter_table.yaml
start: home
goal:
  left_s0: -0.927802
  left_s1: -0.859837
  left_e0: -0.384604
  left_e1: 1.494682
  left_w0: -0.606527
  left_w1: -0.810296
  left_w2: 0.718233
