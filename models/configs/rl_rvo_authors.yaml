# RL-RVO (Han et al., RA-L 2022) as its authors published it: their trained policy
# (hanruihua/rl_rvo_nav, rl_rvo_nav/pre_trained_model/pre_trained/pre_train.pt, MIT licence), converted by
# `swarmnav import-rl-rvo` (src/policy/import_rl_rvo.h) into models/policies/rl_rvo_authors.pt. This file
# says how their code observes and acts; the importer checks the network section against their file.
# Their settings are from pre_train.txt (the run's arguments), their test scripts
# (policy_test_pre_train.py, and policy_test_results.py at bdd4080, which wrote their results.txt) and
# gym_env (ir_gym.py, rvo_inter.py).
table_i:
  a_1: 0.3
  b: 1.0
  a_2: 0.3
  c_1: 1.2
  c_2: 3.0
  f: 0.2
  g: 6.0
  h: 0.9
  D: 0.2         # their input_exp_time = 1 / (exp_time + 0.2)
  K: 4
  R_c: 0.3       # their radius_collision in training (radius 0.2 + radius_exp 0.1, pre_train_world.yaml)
  R_goal: 0.2    # their goal_threshold (policy_test_pre_train.py)
  r_max: 4       # their neighbors_region
  v_min: -1.5
  v_max: 1.5     # their vel_max and v_des speed
  mu: 1.0        # their test scripts' acceler_vel = 1: v' = v + a (training used acceler 0.5)
  m: 5           # their neighbors_num
  l_a: 4.0e-6    # their pi_lr (not used: the policy is not trained here)
  l_v: 5.0e-5    # their vf_lr
  e_1: 1000
  e_2: 2000
  n_1: 4
  n_2: 10
  n_3: 5
# Their rvo_inter.config_vo_inf: the 5 rows of highest risk (ties: nearest), a collision 5 s away or later
# counts as none (ctime_threshold), the features as rvo_inter.py builds them (core/observation.h
# ObservationFeatures::kRlRvoCode).
observation:
  selection: highest_risk
  risk_horizon: 5
  features: rl_rvo_code
world:
  dt: 0.1        # their step_time
  robot_radius: 0.2
  obstacle_radius: 0.1
  obstacle_speed_min: 0.1
  obstacle_speed_max: 0.3
  obstacle_turn_mean: 2.0
  time_limit_factor: 4.0
  time_limit_slack: 10.0
# Their policy_rnn_ac.py rnn_ac with pre_train.txt's arguments: biGRU 256 whose two final states are summed,
# LayerNorm over [o_self, h], actor 256-256 ReLU with a tanh output, critic 256-256 ReLU.
network:
  gru_hidden: 256
  actor_hidden: 256
  critic_hidden: 256
  log_std_init: -1.0
  mean_activation: tanh
  actor_activation: relu
  gru_merge: sum
  sequence: packed
training:
  method: rl-rvo
  action_clip: 1.5
