# The built-in default: tune planner choice and parameters for planning speed
# (L_q, q = 0.7) on three Fetch problems, with small budgets. About five
# minutes on a 2-core machine:  hyperplan optimize configs/quickstart.yaml
problems:
  - ../scenes/problems/fetch_box.yaml
  - ../scenes/problems/fetch_box_turned.yaml
  - ../scenes/problems/fetch_table.yaml
robot: ../robots/fetch.yaml
loss: {name: L_q, q: 0.7}
budgets: {min: 0.5, max: 4.5, eta: 3}     # t = 0.5, 1.5, 4.5 s per problem
optimizer: {name: bohb, seed: 0, brackets: 6}
space: spaces/speed.yaml
engine: auto
output: ../runs/quickstart
