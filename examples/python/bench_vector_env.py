"""Agent-steps per second of swarmnav.vector_env from Python against the same C++ worlds stepped from C++
with no Python between the steps, in one run (16 worlds x 20 robots, 20 m circle, 5 obstacles; zero
actions, 2 threads; the median of 5 rounds of 200 steps each).

    .venv/bin/python examples/python/bench_vector_env.py [--worlds 16] [--robots 20]
"""
import argparse
import statistics
import time

import numpy as np

import swarmnav

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--worlds", type=int, default=16)
p.add_argument("--robots", type=int, default=20)
p.add_argument("--steps", type=int, default=200)
p.add_argument("--rounds", type=int, default=5)
args = p.parse_args()
kw = dict(num_worlds=args.worlds, robots=args.robots, map_size=20.0, obstacles=5, threads=2)
py_env, cpp_env = swarmnav.vector_env(**kw), swarmnav.vector_env(**kw)
actions = np.zeros((py_env.num_envs, 2), np.float32)
py, cpp = [], []
for r in range(args.rounds):
  py_env.reset(seed=r)
  t = time.perf_counter()
  for _ in range(args.steps):
    py_env.step(actions)
  py.append(args.steps * py_env.num_envs / (time.perf_counter() - t))
  cpp_env.reset(seed=r)
  t = time.perf_counter()
  cpp_env.step_zero_in_cpp(args.steps)
  cpp.append(args.steps * cpp_env.num_envs / (time.perf_counter() - t))
a, b = statistics.median(py), statistics.median(cpp)
print(f"{args.worlds} worlds x {args.robots} robots: Python {a:,.0f} agent-steps/s, C++ alone {b:,.0f} agent-steps/s; "
      f"Python overhead {100 * (b / a - 1):.1f} % of the C++ time (median of {args.rounds} rounds of {args.steps} steps)")
