"""Random agents in SwarmNav's 2-D world through the PettingZoo Parallel API, then the shipped policy.

    .venv/bin/python examples/python/random_agents.py        (after scripts/build.sh)
"""
import numpy as np

import swarmnav

env = swarmnav.parallel_env(layout="circle", robots=10, obstacles=5, map_size=10)
rng = np.random.default_rng(0)
for name, act in [("random", lambda obs: {a: rng.uniform(-1.5, 1.5, 2).astype(np.float32) for a in env.agents}),
                  ("policy", lambda obs, p=swarmnav.Policy.load("models/policies/swarmnav.pt"): p.act(obs, env.agents))]:
  obs, infos = env.reset(seed=1000)
  returns = {a: 0.0 for a in env.agents}
  while env.agents:
    obs, rewards, terminations, truncations, infos = env.step(act(obs))
    for a, r in rewards.items():
      returns[a] += r
  arrived = sum(s is not None for s in env.world.arrival_steps)
  print(f"{name}: {env.world.status} after {env.world.steps} steps, {arrived}/{len(returns)} arrived, "
        f"mean return {np.mean(list(returns.values())):.1f}")
