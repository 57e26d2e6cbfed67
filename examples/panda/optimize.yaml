# The worked example of docs/own-robot.md: tune for planning speed on the three
# generated Panda tabletop problems, with small budgets (about a minute on 2 cores).
problems: tabletop/problem*.yaml
robot: panda.yaml
loss: {name: L_q, q: 0.7}
budgets: {min: 0.3, max: 2.7, eta: 3}
optimizer: {name: bohb, seed: 0, brackets: 2}
space: spaces/speed.yaml
output: ../../runs/panda
