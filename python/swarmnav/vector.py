"""A Gymnasium VectorEnv over many 2-D worlds, stepped in C++ on threads."""
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from swarmnav import _actions
from swarmnav._swarmnav import BatchWorld


class SwarmNavVectorEnv(VectorEnv):
  """`num_worlds` worlds of `robots` robots each: num_envs = num_worlds × robots slots, slot s = robot
  s % robots of world s // robots. Per slot the observation, action and reward of the paper (eq. 4, 6,
  15). A robot that arrives or collides terminates; its world goes on, and the slot waits, inactive
  (zero observation, reward 0, `infos["active"]` False), until the world's episode ends (every robot
  done, the first collision, or the time limit: robots still driving are truncated). The world then
  starts its next episode in the same step (autoreset mode SAME_STEP): the step's observations are the
  new episode's, and `infos["final_obs"]` holds the ones the ended slots finished on (where
  `infos["_final_obs"]`). Learning code masks the waiting slots with `infos["active"]`, as SwarmNav's
  own PPO does. Worlds reset from the seed given to reset() (episode e of world k: one fixed seed
  derived from both); the same seed gives the same runs on any thread count."""

  metadata = {"autoreset_mode": AutoresetMode.SAME_STEP}

  def __init__(self, num_worlds=16, robots=20, layout="circle", obstacles=0, static_obstacles=0, map_size=20.0,
               start_jitter=0.0, config="models/configs/swarmnav.yaml", action_clip=1.5, threads=2):
    for name, value in (("num_worlds", num_worlds), ("robots", robots), ("threads", threads)):
      if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name}: must be an integer, got {value!r}")
    self._core = BatchWorld(int(num_worlds), layout=layout, map_size=float(map_size), robots=int(robots),
                            obstacles=int(obstacles), static_obstacles=int(static_obstacles),
                            start_jitter=float(start_jitter), config=config, action_clip=float(action_clip),
                            seed=0, threads=int(threads))
    self.num_envs = self._core.slots
    self.single_observation_space = spaces.Box(-np.inf, np.inf, shape=(self._core.obs_dim,), dtype=np.float32)
    self.single_action_space = spaces.Box(-action_clip, action_clip, shape=(2,), dtype=np.float32)
    self.observation_space = batch_space(self.single_observation_space, self.num_envs)
    self.action_space = batch_space(self.single_action_space, self.num_envs)

  def reset(self, *, seed=None, options=None):
    self._core.reset(_actions.seed_of(seed))
    return self._core.obs, {"active": self._core.active.astype(bool)}

  def step(self, actions):
    actions = np.ascontiguousarray(actions, dtype=np.float32)
    if actions.shape != (self.num_envs, 2):
      raise ValueError(f"actions: expected shape ({self.num_envs}, 2), got {actions.shape}")
    self._core.step(actions)
    term = self._core.terminated.astype(bool)
    trunc = self._core.truncated.astype(bool)
    ended = term | trunc
    infos = {"active": self._core.active.astype(bool)}
    if ended.any():
      infos["final_obs"] = self._core.final_obs
      infos["_final_obs"] = ended
    return self._core.obs, self._core.rewards[:, 0].copy(), term, trunc, infos

  @property
  def episodes(self):
    """World episodes finished since reset()."""
    return self._core.episodes

  def step_zero_in_cpp(self, steps):
    """`steps` steps with zero actions in C++ alone, no Python between them (benchmarks)."""
    self._core.step_zero(int(steps))


def vector_env(**kwargs):
  return SwarmNavVectorEnv(**kwargs)
