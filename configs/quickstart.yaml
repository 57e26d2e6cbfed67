# The built-in default: tune planner choice and parameters for planning speed
# (L_q, q = 0.7) on the first three instances of the Fetch Shelf class (the
# paper's protocol: optimize on three, the other 17 measure generalization),
# with small budgets. A few minutes on a 2-core machine:
#   hyperplan optimize configs/quickstart.yaml
problems:
  - ../scenes/generated/fetch/shelf/problem0001.yaml
  - ../scenes/generated/fetch/shelf/problem0002.yaml
  - ../scenes/generated/fetch/shelf/problem0003.yaml
robot: ../robots/fetch.yaml
loss: {name: L_q, q: 0.7}
budgets: {min: 0.5, max: 4.5, eta: 3}     # t = 0.5, 1.5, 4.5 s per problem
optimizer: {name: bohb, seed: 0, brackets: 6}
space: spaces/speed.yaml
engine: auto
output: ../runs/quickstart
