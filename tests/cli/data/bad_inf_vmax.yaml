table_i:
  v_max: .inf
