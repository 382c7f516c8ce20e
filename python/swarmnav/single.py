"""A single-agent Gymnasium environment: one robot learning among robots driven by a fixed policy."""
import gymnasium as gym
import numpy as np
from gymnasium import spaces

from swarmnav.envs import SwarmNavParallelEnv
from swarmnav.policy import Policy


class SingleRobotEnv(gym.Env):
  """Robot 0 of a SwarmNav 2-D world is the agent; every other robot runs `others` (the shipped policy
  by default). Observation, action and reward are robot 0's (eq. 4, 6, 15). The episode terminates when
  robot 0 reaches its goal or collides, and is truncated when the world's episode ends otherwise (a
  collision between other robots, the time limit)."""

  metadata = {"render_modes": ["rgb_array"]}

  def __init__(self, others="models/policies/swarmnav.pt", render_mode=None, **world):
    self._env = SwarmNavParallelEnv(render_mode=render_mode, **world)
    self._others = others if isinstance(others, Policy) else Policy.load(others)
    self._me = self._env.possible_agents[0]
    self.render_mode = render_mode
    self.observation_space = self._env.observation_space(self._me)
    self.action_space = self._env.action_space(self._me)
    self._obs = None

  def reset(self, *, seed=None, options=None):
    super().reset(seed=seed)
    if seed is None:
      seed = int(self.np_random.integers(0, 2**62))
    self._obs, _ = self._env.reset(seed=seed)
    return self._obs[self._me].copy(), {}

  def step(self, action):
    if self._me not in self._env.agents:
      raise ValueError("step: the episode is over (call reset)")
    others = [a for a in self._env.agents if a != self._me]
    actions = self._others.act(self._obs, others)
    actions[self._me] = np.asarray(action, dtype=np.float32)
    self._obs, rewards, terms, truncs, _ = self._env.step(actions)
    return (self._obs[self._me].copy(), float(rewards[self._me]), bool(terms[self._me]), bool(truncs[self._me]), {})

  def render(self):
    return self._env.render()

  @property
  def world(self):
    return self._env.world
