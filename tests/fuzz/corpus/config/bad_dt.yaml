world:
  dt: 1e308
