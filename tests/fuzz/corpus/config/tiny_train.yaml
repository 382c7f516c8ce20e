# A few-second PPO run for the MPI tests (tests/mpi/mpi_test.sh): two stages, evaluation and
# checkpoints every 2 epochs, so a two-rank run meets every collective of the trainer.
training:
  envs: 2
  rollout_steps: 16
  update_epochs: 2
  minibatches: 2
  lr_actor: 1.0e-3
  lr_critic: 1.0e-3
  reward_scale: 0.1
  eval_every: 2
  eval_trials: 4
  checkpoint_every: 2
network:
  gru_hidden: 8
  actor_hidden: 16
  critic_hidden: 16
stages:
  - name: first
    epochs: 4
    robots: 2
    map_size: 4
    eval_map: 4
  - name: second
    epochs: 4
    robots: [2, 3]
    obstacles: 1
    map_size: 4
    eval_map: 4
