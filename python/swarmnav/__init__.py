"""SwarmNav from Python: the 2-D swarm world as a PettingZoo ParallelEnv and the shipped policies.

    import swarmnav
    env = swarmnav.parallel_env(layout="circle", robots=10, obstacles=5, map_size=10)
    obs, infos = env.reset(seed=1000)
    policy = swarmnav.Policy.load("models/policies/swarmnav.pt")
    while env.agents:
        obs, rewards, terminations, truncations, infos = env.step(policy.act(obs, env.agents))

Every robot is an agent ("robot_0", ...) with the paper's observation (eq. 4), action (Δv of eq. 6)
and reward (eq. 10-15); an episode is trial 0 of `swarmnav eval --seed S` with the same options.
"""
from swarmnav._swarmnav import World2D
from swarmnav.envs import SwarmNavParallelEnv, parallel_env
from swarmnav.policy import Policy
from swarmnav.single import SingleRobotEnv
from swarmnav.vector import SwarmNavVectorEnv, vector_env

try:  # the MuJoCo scenes (a build with the MuJoCo plugin)
  from swarmnav.mujoco_env import SwarmNavMujocoParallelEnv, mujoco_parallel_env
except ImportError:  # pragma: no cover
  pass

__all__ = ["SwarmNavParallelEnv", "SingleRobotEnv", "SwarmNavVectorEnv", "SwarmNavMujocoParallelEnv", "parallel_env",
           "vector_env", "mujoco_parallel_env", "Policy", "World2D"]
