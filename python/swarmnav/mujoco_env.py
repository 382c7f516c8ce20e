"""A PettingZoo ParallelEnv over a MuJoCo scene: every car an agent, driven through the plugin."""
import functools

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from swarmnav import _actions, _swarmnav


class SwarmNavMujocoParallelEnv(ParallelEnv):
  """Any MJCF scene with the SwarmNav plugin (models/scenes/*.xml): every car is an agent (named as in
  the scene: car0, ...). One step is one control period (1 / swarmnav/control_rate s). An agent's
  observation is the policy's input (eq. 4), built from the plugin's LiDAR perception of that car; its
  action (Δv of eq. 6, ±action_clip) goes through the car's onboard pipeline (stuck escape, keep-right,
  goal approach, the Ackermann controller, the safety filter: `options`="safety/enabled=0;..." switches
  them off) in place of the learned policy. Reward: eq. (15) on the next observation. A car terminates
  when its chassis reaches its goal or it touches anything but the ground, and is truncated at the
  scene's time limit. Seeding: reset(seed) starts the scene's seeded run (start jitter, sensor noise,
  pedestrian walks). render_mode="rgb_array": render() draws the scene headless (OSMesa)."""

  metadata = {"name": "swarmnav_mujoco_v0", "render_modes": ["rgb_array"], "is_parallelizable": True}

  def __init__(self, scene, options="", config="models/configs/swarmnav_mujoco.yaml", action_clip=1.5,
               render_mode=None, width=640, height=480, camera="top"):
    if render_mode not in (None, "rgb_array"):
      raise ValueError(f"render_mode: must be None or 'rgb_array', got {render_mode!r}")
    if not isinstance(scene, str) or not scene:
      raise ValueError(f"scene: must be an MJCF file name, got {scene!r}")
    if not isinstance(options, str):
      raise ValueError(f"options: must be a 'key=value;...' string, got {options!r}")
    self._core = _swarmnav.MujocoScene(scene, options=options, config=config)
    self.render_mode = render_mode
    self._view = (int(width), int(height), str(camera))
    self._clip = float(action_clip)
    self.possible_agents = list(self._core.names)
    self._index = {a: i for i, a in enumerate(self.possible_agents)}
    self.agents = []

  @functools.lru_cache(maxsize=None)
  def observation_space(self, agent):
    return spaces.Box(-np.inf, np.inf, shape=(self._core.obs_dim,), dtype=np.float32)

  @functools.lru_cache(maxsize=None)
  def action_space(self, agent):
    return spaces.Box(-self._clip, self._clip, shape=(2,), dtype=np.float32)

  def reset(self, seed=None, options=None):
    self._core.reset(_actions.seed_of(seed))
    self.agents = list(self.possible_agents)
    obs = self._core.obs
    return {a: obs[self._index[a]].copy() for a in self.agents}, {a: {} for a in self.agents}

  def step(self, actions):
    if not self.agents:
      raise ValueError("step: the episode is over (call reset)")
    a = np.clip(_actions.gather(actions, self.agents, self._index, len(self.possible_agents)), -self._clip, self._clip)
    self._core.step(a)
    obs, rewards, dones = self._core.obs, self._core.rewards, self._core.dones
    at_goal, collided = self._core.at_goal, self._core.collided
    out = ({}, {}, {}, {}, {})
    for agent in self.agents:
      i = self._index[agent]
      ended = bool(dones[i])
      term = ended and bool(at_goal[i] or collided[i])
      out[0][agent] = obs[i].copy()
      out[1][agent] = float(rewards[i, 0])
      out[2][agent] = term
      out[3][agent] = ended and not term
      out[4][agent] = {}
    self.agents = [g for g in self.agents if not (out[2][g] or out[3][g])]
    return out

  def render(self):
    """An RGB frame (height x width x 3, uint8) of the scene now, drawn headless with OSMesa from `camera`
    ("top", "track:car0" or an MJCF camera's name, as `swarmnav render --camera`)."""
    if self.render_mode is None:
      return None
    return self._core.render(*self._view)

  def close(self):
    pass

  @property
  def time(self):
    """The scene's simulated time [s]."""
    return self._core.time


def mujoco_parallel_env(scene, **kwargs):
  return SwarmNavMujocoParallelEnv(scene, **kwargs)
