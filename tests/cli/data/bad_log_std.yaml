network:
  log_std_init: .nan
