# kill_train.sh: a PPO run of many short epochs with a resumable checkpoint after each, so a SIGKILL at
# a random instant often lands inside a checkpoint write.
training:
  envs: 4
  rollout_steps: 32
  update_epochs: 2
  minibatches: 2
  eval_every: 0
  checkpoint_every: 1
network:
  gru_hidden: 8
  actor_hidden: 16
  critic_hidden: 16
stages:
  - name: first
    epochs: 60
    robots: 2
    map_size: 4
    eval_map: 4
  - name: second
    epochs: 60
    robots: [2, 3]
    obstacles: 1
    map_size: 4
    eval_map: 4
