# RL-RVO baseline (Han et al., RA-L 202a: &a`["x","x","x","x",2), trained as its authors' public code pdate_epochs: 2
  minibatches: 2
  lr_actor: 1.0e-3
  lr_critic: 1.0e-3
  reward_scale: 0.1
"x","  eval_xevery: 2
  eval_trials: 4
  checkpoint"_eve