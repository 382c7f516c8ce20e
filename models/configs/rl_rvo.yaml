# RL-RVO baseline (Han et al., RA-L 2022), trained as its authors' public code trains it (rl_rvo_nav with
# intelligent-robot-simulator v2.5: gym_env/envs/ir_gym.py, rvo_inter.py, policy_train/train_process_s1.py,
# train_process_s2.py, multi_ppo.py), on our trainer. Every difference is listed in src/policy/README.md
# ("RL-RVO as we retrained it with their recipe"); the main ones are the network width (32/64 instead of 256) and the
# PPO update (ours), both for the CPU budget.
table_i:
  a_1: 0.3
  b: 1.0
  a_2: 0.3
  c_1: 1.2
  c_2: 3.0
  f: 0.2
  g: 6.0
  h: 0.9
  D: 0.2         # risk 1/(ξ + 0.2), as their input_exp_time
  K: 4
  R_c: 0.3       # the VO / RVO radius: R_c + r_j = 0.5 m, their r + mr
  R_goal: 0.2
  r_max: 4       # their neighbors_region
  v_min: -1.5
  v_max: 1.5     # their vxmax = vymax = 1.5
  mu: 0.5        # their acceler: v' = v + 0.5·a
  m: 5           # their neighbors_num
  l_a: 2.0e-7
  l_v: 5.0e-6
  e_1: 1000
  e_2: 2000
  n_1: 4
  n_2: 10
  n_3: 5
# Their observation: the 5 neighbours of highest risk (ties: nearest), risk 0 for a collision 5 s away or
# later (their ctime_threshold).
observation:
  selection: highest_risk
  risk_horizon: 5
world:
  dt: 0.1
  robot_radius: 0.2
  obstacle_radius: 0.1
  obstacle_speed_min: 0.1
  obstacle_speed_max: 0.3
  obstacle_turn_mean: 2.0
  time_limit_factor: 4.0
  time_limit_slack: 10.0
network:
  gru_hidden: 32          # per GRU direction (theirs: 256, the two directions summed)
  actor_hidden: 64        # both hidden actor layers, tanh (theirs: 256, ReLU)
  critic_hidden: 64       # both hidden critic layers, ReLU (theirs: 256)
  log_std_init: -1.0
  mean_activation: tanh   # theirs: the mean a ∈ (−1, 1)
training:
  method: rl-rvo-ours     # our retrained RL-RVO (`rl-rvo` is the authors' published policy, rl_rvo_authors.pt)
  reward: rl-rvo          # their r_rvo only, before the step on the command v' (core/reward.h RlRvoReward)
  on_collision: restart   # their reset_one: a robot that collided starts again from its start
  max_episode_steps: 150  # their max_ep_len (also for a robot waiting at its goal: it starts again)
  on_arrival: stay        # an arrived robot stays in the episode, rewarded at its goal, until all arrived
  collision_margin: 0.1   # a training collision at centre distance 0.5 m (their env_train check)
  envs: 8
  rollout_steps: 128
  gamma: 0.99
  gae_lambda: 0.97        # their lam
  update_epochs: 4        # ours, as SwarmNav's dense stages (theirs: per robot 50 full-batch policy and 50 value iterations)
  minibatches: 8
  clip_coef: 0.2
  vf_coef: 0.5
  ent_coef: 0.0
  max_grad_norm: 0.5
  target_kl: 0.05         # their target_kl
  lr_actor: 3.0e-4        # ours (theirs 4e-6 / 5e-5 over 50 full-batch iterations)
  lr_critic: 1.0e-3
  reward_scale: 0.1
  action_clip: 1.5
  eval_every: 25
  eval_trials: 20
  checkpoint_every: 25
# Their curriculum: a fixed circle of radius 4 m (our circle layout on an 8 m map), 4 robots (250 epochs ×
# 500 steps = 0.5 M robot-steps), then 10 robots (2000 × 500 steps = 10 M). Ours: 8 worlds × 128 steps
# per epoch; stage 1 matches their 0.5 M robot-steps; stage 2 (10 240 robot-steps per epoch: robots
# that arrived stay in the episode) runs 4950 epochs (51.20 M robot-steps in all), and stage 3, 360 more
# epochs of the same, brings the run to 54.89 M robot-steps, at least the 54.83 M of the shipped
# seventeen-stage SwarmNav run (src/policy/README.md), 5.2x the authors' 10.5 M. Stage 3 starts with a
# fresh optimiser (reset_optimizer): the shipped 51.20 M-step checkpoint has no optimiser state, and this
# is how the run was continued from it exactly (src/policy/README.md, "RL-RVO as we retrained it with their recipe").
stages:
  - name: stage1
    epochs: 125
    robots: 4
    obstacles: 0
    map_size: 8
    layouts: [circle]
    use_ap: false
    eval_map: 8
    eval_robots: 4
  - name: stage2
    epochs: 4950
    robots: 10
    obstacles: 0
    map_size: 8
    layouts: [circle]
    use_ap: false
    eval_map: 8
    eval_robots: 10
  - name: stage3
    epochs: 360
    robots: 10
    obstacles: 0
    map_size: 8
    layouts: [circle]
    use_ap: false
    reset_optimizer: true
    eval_map: 8
    eval_robots: 10
