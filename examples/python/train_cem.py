"""The cross-entropy method (CEM) on swarmnav.SingleRobotEnv: a linear policy for robot 0 among five
robots driven by the shipped policy, numpy only: about 40 s on one core.

    .venv/bin/python examples/python/train_cem.py --out DIR [--iterations 40] [--seed 0]

Writes DIR/cem_log.csv (per iteration: the population's mean return, the elite's, and the mean return of
the distribution's mean on held-out test seeds) and prints a summary. Each iteration draws its training
seeds from the run's --seed; the test seeds (20 000 + k) were never run while its settings (iterations,
population, elite, episodes) were chosen, which looked at the training returns and seeds 10 000 + k.
"""
import argparse
import csv
import os
import sys

import numpy as np

import swarmnav

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("--out", required=True, help="output directory")
p.add_argument("--iterations", type=int, default=40)
p.add_argument("--population", type=int, default=48)
p.add_argument("--elite", type=int, default=8)
p.add_argument("--episodes", type=int, default=3, help="training episodes per candidate")
p.add_argument("--seed", type=int, default=0)
args = p.parse_args()
if args.iterations < 1 or args.population < 2 or not 1 <= args.elite <= args.population or args.episodes < 1:
  sys.exit("train_cem.py: --iterations >= 1, --population >= 2, 1 <= --elite <= --population, --episodes >= 1")

env = swarmnav.SingleRobotEnv(layout="circle", robots=6, obstacles=2, map_size=8)
dim = env.observation_space.shape[0]
clip = float(env.action_space.high[0])
rng = np.random.default_rng(args.seed)
TEST_SEEDS = [20_000 + k for k in range(8)]  # held out: never run while the settings were chosen


def episode_return(theta, seed):
  W, b = theta[: 2 * dim].reshape(2, dim), theta[2 * dim:]
  obs, _ = env.reset(seed=int(seed))
  total, done = 0.0, False
  while not done:
    action = np.clip(W @ obs + b, -clip, clip).astype(np.float32)
    obs, r, term, trunc, _ = env.step(action)
    total += r
    done = term or trunc
  return total


mean, std = np.zeros(2 * dim + 2), np.full(2 * dim + 2, 0.3)
os.makedirs(args.out, exist_ok=True)
rows = []
for it in range(args.iterations):
  seeds = rng.integers(0, 2**31, size=args.episodes)
  population = mean + std * rng.standard_normal((args.population, mean.size))
  returns = np.array([np.mean([episode_return(th, s) for s in seeds]) for th in population])
  elite = population[np.argsort(returns)[-args.elite:]]
  mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.02
  test = float(np.mean([episode_return(mean, s) for s in TEST_SEEDS]))
  rows.append((it, float(returns.mean()), float(np.sort(returns)[-args.elite:].mean()), test))
  print(f"[cem] iteration {it + 1}/{args.iterations}: population {rows[-1][1]:.1f}, elite {rows[-1][2]:.1f}, "
        f"test {test:.1f}", file=sys.stderr, flush=True)
tmp = os.path.join(args.out, ".cem_log.csv.tmp")
with open(tmp, "w", newline="") as f:
  w = csv.writer(f)
  w.writerow(["iteration", "mean_return", "elite_return", "test_return"])
  for r in rows:
    w.writerow([r[0], f"{r[1]:.4f}", f"{r[2]:.4f}", f"{r[3]:.4f}"])
os.replace(tmp, os.path.join(args.out, "cem_log.csv"))
print(f"test return (seeds {TEST_SEEDS[0]}-{TEST_SEEDS[-1]}): {rows[0][3]:.1f} after iteration 1, {rows[-1][3]:.1f} after "
      f"{args.iterations}; log: {os.path.join(args.out, 'cem_log.csv')}")
