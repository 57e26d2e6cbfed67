# CI smoke run: the quickstart's problems at tiny budgets, two brackets (about a minute).
problems:
  - ../scenes/problems/fetch_box.yaml
  - ../scenes/problems/fetch_table.yaml
loss: L_q
budgets: {min: 0.2, max: 0.6, eta: 3}
optimizer: {name: bohb, seed: 0, brackets: 2}
space: spaces/speed.yaml
engine: auto
output: ../runs/smoke
