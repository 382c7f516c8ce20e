"""The checks every SwarmNav environment makes on a reset's seed and a step's actions."""
import numpy as np


def gather(actions, live, index, count):
  """The (count x 2) float32 array of a step from a PettingZoo action dict: an action of shape (2,) and
  finite values for every agent in `live`, none for an agent not in `index`. Raises ValueError naming the
  agent."""
  for agent in actions:
    if agent not in index:
      raise ValueError(f"actions: unknown agent {agent!r}")
  out = np.zeros((count, 2), dtype=np.float32)
  for agent in live:
    if agent not in actions:
      raise ValueError(f"actions: no action for {agent}")
    act = np.asarray(actions[agent], dtype=np.float32)
    if act.shape != (2,):
      raise ValueError(f"actions[{agent!r}]: expected shape (2,), got {act.shape}")
    if not np.all(np.isfinite(act)):
      raise ValueError(f"actions[{agent!r}]: not finite: {act}")
    out[index[agent]] = act
  return out


def seed_of(seed):
  """reset()'s seed: a non-negative integer, or a fresh one for None. Raises ValueError otherwise."""
  if seed is None:
    return int(np.random.SeedSequence().entropy % (2**63))
  if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
    raise ValueError(f"seed: must be a non-negative integer, got {seed!r}")
  return int(seed)
