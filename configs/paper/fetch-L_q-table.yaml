# Table I row: Fetch, planning speed (L_q, q = 0.7), Table: optimized on
# the first three instances of the Table class, at the 2021 code's budgets
# (HpBandSter BOHB, eta 3, max 729 s, 7 iterations: 34,992 budget-seconds per
# problem) and tested at 120 s per problem. Run by `hyperplan table1 configs/paper`.
problems:
  - ../../scenes/generated/fetch/table/problem0001.yaml
  - ../../scenes/generated/fetch/table/problem0002.yaml
  - ../../scenes/generated/fetch/table/problem0003.yaml
loss: {name: L_q, q: 0.7}
budgets: {max: 729, iterations: 7, eta: 3}
test_budget: 120
optimizer: {name: bohb, seed: 0}
space: spaces/speed.yaml
engine: auto
output: ../../runs/paper/fetch-L_q-table
