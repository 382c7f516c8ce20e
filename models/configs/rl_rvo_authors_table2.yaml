# Table II's config (models/configs/swarmnav.yaml) with one change: R_c 0.4, the radius_collision of RL-RVO's
# authors' test world (radius 0.2 + radius_exp 0.2, rl_rvo_nav/pre_trained_model/test_world.yaml). Used to measure
# how much of the gap between their policy here and the paper's RL-RVO column that radius explains
# (src/policy/README.md, "RL-RVO as its authors published it").
# SwarmNav configuration. `table_i` is the paper's Table I, each constant named as there.
# `world` holds the 2-D world's settings that Table I does not list (Sec. V-A).
table_i:
  a_1: 0.3      # eq. (10) baseline reward outside the RVO
  b: 1.0        # eq. (10) weight of |v - v_des|
  a_2: 0.3      # eq. (10) baseline reward inside the RVO
  c_1: 1.2      # eq. (10) weight of 1/(xi + f) inside the RVO
  c_2: 3.0      # eq. (10) weight of 1/(xi + f) close to collision
  f: 0.2        # eq. (10)
  g: 6.0        # eq. (13), (14)
  h: 0.9        # eq. (12)
  D: 0.2        # eq. (5)
  K: 4          # eq. (7)
  R_c: 0.4      # virtual radius [m]: their test world's radius_collision (swarmnav.yaml: 0.3)
  R_goal: 0.2   # goal radius [m]
  r_max: 4      # sensing range [m]
  v_min: -1.5   # eq. (6) per-component lower bound [m/s]
  v_max: 1.5    # [m/s]
  mu: 1.0       # eq. (6)
  m: 5          # neighbours in the observation
  l_a: 2.0e-7   # actor learning rate (Table I)
  l_v: 5.0e-6   # critic learning rate (Table I)
  e_1: 1000     # stage-1 epochs
  e_2: 2000     # stage-2 epochs
  n_1: 4        # stage-1 robots
  n_2: 10       # stage-2 robots
  n_3: 5        # stage-2 dynamic obstacles
world:
  dt: 0.1
  robot_radius: 0.2
  obstacle_radius: 0.1
  obstacle_speed_min: 0.1
  obstacle_speed_max: 0.3
  obstacle_turn_mean: 2.0
  time_limit_factor: 4.0
  time_limit_slack: 10.0
# Policy network (Fig. 1, Sec. IV-C); the paper gives no sizes.
network:
  gru_hidden: 32      # per GRU direction
  actor_hidden: 64    # both hidden actor layers (tanh)
  critic_hidden: 64   # both hidden critic layers (ReLU)
  log_std_init: -1.0  # initial state-independent log-std of the Δv Gaussian (std ≈ 0.37 m/s)
# PPO (src/policy/ppo.cc). Table I's l_a = 2e-7 and l_v = 5e-6 barely move Adam here, so the learning
# rates are overridden (see README for the curves).
training:
  method: swarmnav
  envs: 8
  rollout_steps: 128
  gamma: 0.99
  gae_lambda: 0.95
  update_epochs: 10
  minibatches: 8
  clip_coef: 0.2
  vf_coef: 0.5
  ent_coef: 0.0
  max_grad_norm: 0.5
  target_kl: 0.03
  lr_actor: 3.0e-4
  lr_critic: 1.0e-3
  reward_scale: 0.1   # rewards × 0.1 before GAE keeps the value loss O(1)
  collision_penalty: 50  # |r_c| in training (Table I: g = 6); see src/policy/README.md
  action_clip: 1.5
  eval_every: 20
  eval_trials: 200
  checkpoint_every: 25
# Staged curriculum (Sec. IV-F), randomised so the policy learns avoidance rather than one circle
# pattern: stage 1 = robots only (Table I's n_1 = 4 up to 8, circle and random layouts, 6-10 m maps,
# r_rvo + r_g + r_c); stage 2 = 8 to n_2 = 10 robots with 3 to n_3 = 5 dynamic obstacles, 10 m map, 2/3
# circle, + r_ap (goal-region amplification), continuing from stage 1. Epoch counts are ours (Table I's
# e_1 = 1000, e_2 = 2000 do not fit the one-hour budget on 2 cores). Stages 3-6 (ours) fine-tune on
# denser obstacles at falling learning rates, each annealed to 0: after stage 2 the robots no longer
# collide with each other, but a single robot among 5 obstacles still collided in 4 of 100 circles
# (checkpoint of stage-2 epoch 375). Stages 5 and 6 double the collision penalty (100). Evaluation
# during stages 2-6 (and best-<stage>.pt) uses the circle, 10 m, 10 robots, 5 obstacles.
# Stages 7-9 (ours, the density curriculum): 10-40, then 20-60 robots with 0-10 dynamic obstacles in
# 10-20 m maps, so crowds of Table II's dense rows and Table III meet in the centre, then 15-30 robots
# with 3-10 obstacles in 8-12 m maps (the densest obstacle rows); a robot counts as collided in training
# once a surface gap falls below 5 cm (collision_margin; evaluation is contact), which turns the grazing
# passes that failed the dense rows into penalised collisions; 4 update epochs per batch (the batches
# are 2-6x larger). Evaluated on Table II's 10 m, 20 robots, 5 obstacles row. Stages 10-11 (ours): two
# more rounds of stage 9's scenarios, 300 epochs each, chosen on the selection seed over a round of
# 40-60 robots and over a larger margin against obstacles (src/policy/README.md, runs j1-j5).
# Stages 12-14 (ours): three more rounds of stage 9's scenarios with eq. (10)'s |v - v_des| weight b
# halved in their training worlds (`reward: {b: 0.5}`; evaluation and every table keep Table I's b = 1),
# chosen on the selection seed against the same rounds at b = 1 and against faster, more often turning
# obstacles (src/policy/README.md, "Stages 12-14"). Stages 15-16 (ours): a fourth round at b = 0.5, then
# one with twice the worlds per batch (envs: 16, 150 epochs: the same robot-steps as a round), chosen on
# the selection seed over a quarter b, a lower learning rate and a plain fifth round (src/policy/README.md,
# "Stages 15-16"). Stage 17 (ours): stage 16 once more, starting with the actor's log-std put back to
# -1.5 (std 0.22 m/s; it had fallen to -3.8, so training no longer explored) and a fresh optimiser (so
# the shipped sixteen-stage checkpoint could be continued exactly), chosen on the selection seed over
# five other one-round changes (src/policy/README.md, "Stage 17").
# models/policies/swarmnav.pt is final.pt (the end of stage 17; stage16.pt, stage14.pt and stage11.pt were
# shipped before and are kept as swarmnav_stage16.pt, swarmnav_stage14.pt and swarmnav_stage11.pt);
# models/policies/swarmnav_stage6.pt
# is stage6.pt (the MuJoCo corridor's policy and the start of the MuJoCo fine-tunes). src/policy/README.md
# has the runs and how each was chosen.
stages:
  - name: stage1
    epochs: 100
    robots: [4, 8]
    obstacles: 0
    map_size: [6, 10]
    layouts: [circle, random]
    use_ap: false
    eval_robots: 4
  - name: stage2
    epochs: 700
    robots: [8, 10]
    obstacles: [3, 5]
    map_size: 10
    layouts: [circle, circle, random]
    use_ap: true
    eval_robots: 10
    eval_obstacles: 5
  - name: stage3
    epochs: 200
    robots: [4, 10]
    obstacles: [5, 10]
    map_size: 10
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.5
    anneal_lr: true
    eval_robots: 10
    eval_obstacles: 5
  - name: stage4
    epochs: 300
    robots: [8, 10]
    obstacles: [5, 8]
    map_size: 10
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    eval_robots: 10
    eval_obstacles: 5
  - name: stage5
    epochs: 300
    robots: [8, 10]
    obstacles: [5, 8]
    map_size: 10
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    eval_robots: 10
    eval_obstacles: 5
  - name: stage6
    epochs: 200
    robots: [8, 10]
    obstacles: [5, 8]
    map_size: 10
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.1
    anneal_lr: true
    collision_penalty: 100
    eval_robots: 10
    eval_obstacles: 5
  - name: stage7
    epochs: 300
    robots: [10, 40]
    obstacles: [0, 10]
    map_size: [10, 20]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.5
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    eval_robots: 20
    eval_obstacles: 5
  - name: stage8
    epochs: 200
    robots: [20, 60]
    obstacles: [0, 10]
    map_size: [12, 20]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage9
    epochs: 200
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage10
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage11
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage12
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage13
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage14
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage15
    epochs: 300
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage16
    epochs: 150
    envs: 16
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
  - name: stage17
    epochs: 150
    envs: 16
    robots: [15, 30]
    obstacles: [3, 10]
    map_size: [8, 12]
    layouts: [circle, circle, random]
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
    collision_margin: 0.05
    update_epochs: 4
    reward: {b: 0.5}
    reset_optimizer: true
    log_std: -1.5
    eval_robots: 20
    eval_map: 10
    eval_obstacles: 5
