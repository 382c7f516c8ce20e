reward:
  g: 3
