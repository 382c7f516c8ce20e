# The world of RL-RVO's authors' own test of their policy (rl_rvo_nav/pre_trained_model/test_world.yaml
# and policy_test_pre_train.py; policy_test_world.yaml and policy_test_results.py at bdd4080 wrote their
# results.txt): radius 0.2 m with radius_exp 0.2, so their VO radius r + mr = 0.4 + 0.2 m (R_c 0.4 here),
# goals reached within 0.2 m, at most 300 steps of 0.1 s (a 30 s limit). Run with
#   swarmnav eval --method rl-rvo --config models/configs/rl_rvo_authors_test.yaml --layout circle --map 8 --robots 6 ...
# (their circle: 6 robots on a radius-4 m circle, each bound for the opposite point). Their collision
# test there is contact (centre distance <= 0.4 m), as ours.
table_i:
  a_1: 0.3
  b: 1.0
  a_2: 0.3
  c_1: 1.2
  c_2: 3.0
  f: 0.2
  g: 6.0
  h: 0.9
  D: 0.2
  K: 4
  R_c: 0.4       # their radius_collision in the test world (0.2 + radius_exp 0.2)
  R_goal: 0.2
  r_max: 4
  v_min: -1.5
  v_max: 1.5
  mu: 1.0
  m: 5
  l_a: 4.0e-6
  l_v: 5.0e-5
  e_1: 1000
  e_2: 2000
  n_1: 4
  n_2: 10
  n_3: 5
world:
  dt: 0.1
  robot_radius: 0.2
  obstacle_radius: 0.1
  obstacle_speed_min: 0.1
  obstacle_speed_max: 0.3
  obstacle_turn_mean: 2.0
  time_limit_factor: 3.75  # 3.75 x (8 m / 1.5 m/s) + 10 s = 30 s on their 8 m circle: their max_ep_len = 300 steps
  time_limit_slack: 10.0
