# SwarmNav fine-tuned in MuJoCo (issue #16): PPO continued from models/policies/swarmnav_statics.pt with
# every episode run in the four real-world scenes through the plugin: Ackermann cars, 72-ray LiDAR
# perception, 10 Hz control, the scenes' own sensor noise and start jitter, friction and car masses
# randomised per episode. The hand-written onboard layers (safety filter, keep-right, stuck escape, goal
# approach) are off, so the policy alone is trained (and rewarded, eq. 15) for what the cars do. The
# same Table I, network and PPO update settings as swarmnav_statics.yaml, with 64 control periods per
# world and epoch and the evaluation in MuJoCo; runs/mujoco/best-mujoco.pt is
# models/policies/swarmnav_mujoco.pt (wall time and results: models/policies/README.md, src/policy/README.md):
#   OPENBLAS_NUM_THREADS=1 swarmnav train --config models/configs/swarmnav_mujoco.yaml --init models/policies/swarmnav_statics.pt --out runs/mujoco --seed 1 --threads 2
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
  R_c: 0.3      # virtual radius [m]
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
  rollout_steps: 64    # control periods (6.4 s) per world per epoch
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
  eval_trials: 20   # MuJoCo episodes (4 per entry of scenes), the actor's mean action
  checkpoint_every: 5
stages:
  - name: mujoco
    epochs: 600
    backend: mujoco
    # World e runs scenes[e % 5]: the corridor (two cars head-on in each lane, the hardest without the
    # layers: 0/10 after a 200-epoch run with each scene once) twice as often as the others.
    scenes: [models/scenes/real_random.xml, models/scenes/real_corridor.xml,
             models/scenes/real_circle_static.xml, models/scenes/real_circle_pedestrians.xml,
             models/scenes/real_corridor.xml]
    scene_options: "safety/enabled=0;keep_right/enabled=0;escape/enabled=0;approach/enabled=0"
    friction: [0.8, 1.2]   # every geom's sliding friction x this, per episode
    mass: [0.9, 1.1]       # every car body's mass and inertia x this, per episode
    envs: 10               # 2 worlds per entry of scenes
    use_ap: true
    lr_scale: 0.3
    anneal_lr: true
    collision_penalty: 100
