"""PettingZoo environments over SwarmNav's worlds."""
import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from swarmnav import _actions
from swarmnav._swarmnav import World2D

LAYOUTS = ("circle", "random", "corridor")


class SwarmNavParallelEnv(ParallelEnv):
  """The 2-D world of the paper, every robot an agent.

  Observation of an agent: the policy's input, o_self (6 values) then the m neighbour rows of eq. (4)
  (8 values each), float32. Action: Δv (2 values, eq. 6), clipped to ±action_clip. Reward: eq. (15).
  An agent terminates when it reaches its goal or collides; the episode ends for all at the first
  collision (as a `swarmnav eval` trial) or at the time limit (truncation). Agents that terminated or
  were truncated leave `agents`, as the Parallel API specifies.
  """

  metadata = {"name": "swarmnav_world2d_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

  def __init__(self, layout="circle", robots=10, obstacles=0, static_obstacles=0, map_size=10.0,
               start_jitter=0.0, config="models/configs/swarmnav.yaml", action_clip=1.5, render_mode=None):
    if layout not in LAYOUTS:
      raise ValueError(f"layout: must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    for name, value in (("robots", robots), ("obstacles", obstacles), ("static_obstacles", static_obstacles)):
      if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name}: must be an integer, got {value!r}")
    if render_mode not in (None, "rgb_array"):
      raise ValueError(f"render_mode: must be None or 'rgb_array', got {render_mode!r}")
    self.render_mode = render_mode
    self._world = World2D(layout=layout, map_size=float(map_size), robots=int(robots), obstacles=int(obstacles),
                          static_obstacles=int(static_obstacles), start_jitter=float(start_jitter), config=config,
                          action_clip=float(action_clip))
    self._clip = float(action_clip)
    self.possible_agents = [f"robot_{i}" for i in range(self._world.robots)]
    self._index = {a: i for i, a in enumerate(self.possible_agents)}
    self.agents = []
    self._dim = self._world.obs_dim

  @functools.lru_cache(maxsize=None)
  def observation_space(self, agent):
    return spaces.Box(-np.inf, np.inf, shape=(self._dim,), dtype=np.float32)

  @functools.lru_cache(maxsize=None)
  def action_space(self, agent):
    return spaces.Box(-self._clip, self._clip, shape=(2,), dtype=np.float32)

  def _observations(self):
    obs = self._world.obs
    return {a: obs[self._index[a]].copy() for a in self.agents}

  def reset(self, seed=None, options=None):
    self._world.reset(_actions.seed_of(seed))
    self.agents = list(self.possible_agents)
    return self._observations(), {a: {} for a in self.agents}

  def step(self, actions):
    if not self.agents:
      raise ValueError("step: the episode is over (call reset)")
    a = _actions.gather(actions, self.agents, self._index, len(self.possible_agents))
    self._world.step(a)
    rewards_all, term_all, truncated = self._world.rewards, self._world.terminated, self._world.truncated
    obs = self._world.last_obs  # each agent's observation at the step's end (its final one if it left)
    observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
    for agent in self.agents:
      i = self._index[agent]
      observations[agent] = obs[i].copy()
      rewards[agent] = float(rewards_all[i, 0])
      terminations[agent] = bool(term_all[i])
      truncations[agent] = bool(truncated and not term_all[i])
      infos[agent] = {}
    self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
    return observations, rewards, terminations, truncations, infos

  def render(self):
    """A top-down frame (RGB, 240 x 240): robots blue, goals green."""
    if self.render_mode is None:
      return None
    size = 240
    img = np.full((size, size, 3), 255, dtype=np.uint8)
    half = self._world.map_size / 2 + 1.0
    def px(x, y):
      return (int((x + half) / (2 * half) * (size - 1)), int((half - y) / (2 * half) * (size - 1)))
    for (gx, gy) in self._world.goals:
      c, r = px(gx, gy)
      img[max(r - 2, 0):r + 3, max(c - 2, 0):c + 3] = (60, 180, 75)
    for (x, y) in self._world.positions64:
      c, r = px(x, y)
      img[max(r - 2, 0):r + 3, max(c - 2, 0):c + 3] = (40, 90, 220)
    return img

  def close(self):
    pass

  @property
  def world(self):
    """The C++ world (positions, goals, steps, status, arrival_steps)."""
    return self._world


def parallel_env(**kwargs):
  """A SwarmNavParallelEnv (PettingZoo's `parallel_env()` convention)."""
  return SwarmNavParallelEnv(**kwargs)
