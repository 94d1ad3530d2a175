name: bad
seed: 7
steps: 20
  trials: 1
