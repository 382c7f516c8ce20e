training:
  lr_actor: -1
