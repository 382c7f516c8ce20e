network:
  gru_hidden: 100000000
