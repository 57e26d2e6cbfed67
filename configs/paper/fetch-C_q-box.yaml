# The convergence row: Fetch, convergence to optimality (C_q, q = 0.7, 10 runs
# of t/10 each), optimized on the first three instances of the Box class over
# the convergence space, at the 2021 code's budgets (max 2187 s, 4 iterations:
# 34,992 budget-seconds per problem) and tested at 300 s per problem.
# Run by `hyperplan table1 configs/paper`.
problems:
  - ../../scenes/generated/fetch/box/problem0001.yaml
  - ../../scenes/generated/fetch/box/problem0002.yaml
  - ../../scenes/generated/fetch/box/problem0003.yaml
loss: {name: C_q, q: 0.7, m: 10}
budgets: {max: 2187, iterations: 4, eta: 3}
test_budget: 300
optimizer: {name: bohb, seed: 0}
space: spaces/convergence.yaml
engine: auto
output: ../../runs/paper/fetch-C_q-box
