training:
  minibatches: 100000
