# Training throughput on 1 vs 2 MPI ranks (scripts/mpi_speedup.sh): the shipped network (models/configs/
# swarmnav.yaml) on one dense stage like its stages 9-11 (15-30 robots among 3-10 obstacles, 8-12 m),
# 8 epochs. Not a training recipe: a fixed amount of collection and updates to time.
training:
  envs: 8
  rollout_steps: 128
  update_epochs: 4
  minibatches: 8
  target_kl: 0.03
  collision_penalty: 100
  eval_every: 0
  checkpoint_every: 8
network:
  gru_hidden: 32
  actor_hidden: 64
  critic_hidden: 64
stages:
  - name: dense
    epochs: 8
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, random]
    eval_map: 10
    eval_robots: 20
    eval_obstacles: 5
