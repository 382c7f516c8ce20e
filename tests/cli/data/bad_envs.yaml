training:
  envs: 1000000000
