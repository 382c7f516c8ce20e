world:
  sensing_noise: 2
