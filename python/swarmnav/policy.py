"""The shipped policies in Python: checkpoints run torch-free by the project's own forward pass."""
import numpy as np

from swarmnav import _swarmnav


class Policy:
  """A SwarmNav or RL-RVO checkpoint (with its .json sidecar), as `swarmnav eval` runs it."""

  def __init__(self, core):
    self._core = core

  @classmethod
  def load(cls, path):
    """Loads a checkpoint; relative paths are found as the CLI finds them (working directory, then
    $SWARMNAV_ROOT, then the source tree). Raises ValueError naming the file on a bad checkpoint."""
    return cls(_swarmnav.Policy(str(path)))

  @property
  def obs_dim(self):
    return self._core.obs_dim

  def mean(self, obs):
    """The mean action of each row of obs (n x obs_dim, float32)."""
    obs = np.ascontiguousarray(obs, dtype=np.float32)
    if obs.ndim != 2:
      raise ValueError(f"obs: expected a 2-D array (n, {self.obs_dim}), got shape {obs.shape}")
    return self._core.mean(obs)

  def act(self, observations, agents=None):
    """Actions for a PettingZoo observation dict: of `agents` (default: every key), in that order, as one
    batch. Pass env.agents after a step: its observations also hold the final ones of agents that just
    left, and the batch the C++ planner runs is the robots still active (the forward pass's floating-point
    sums depend on the batch, so the same batch gives `swarmnav eval`'s actions bit for bit)."""
    agents = list(observations) if agents is None else list(agents)
    if not agents:
      return {}
    out = self.mean(np.stack([observations[a] for a in agents]))
    return {a: out[k] for k, a in enumerate(agents)}
