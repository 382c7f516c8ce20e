"""The `swarmnav` Python package: PettingZoo's own API tests on the 2-D world's ParallelEnv (three
layouts), an episode of the shipped policy from Python equal to `swarmnav eval` of the same seed, and
bad arguments raising ValueError naming the argument. Run by ctest (tests/python/CMakeLists.txt)."""
import csv
import os
import subprocess

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

import swarmnav

ROOT = os.environ.get("SWARMNAV_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("SWARMNAV_BIN", os.path.join(ROOT, "build", "bin", "swarmnav"))
POLICY = "models/policies/swarmnav.pt"

LAYOUTS = [dict(layout="circle", robots=10, obstacles=5, map_size=10),
           dict(layout="random", robots=8, obstacles=2, map_size=10),
           dict(layout="corridor", robots=6, obstacles=0, map_size=10)]


@pytest.mark.parametrize("kwargs", LAYOUTS, ids=lambda k: k["layout"])
def test_pettingzoo_parallel_api(kwargs):
  parallel_api_test(swarmnav.parallel_env(**kwargs), num_cycles=200)


@pytest.mark.parametrize("kwargs", LAYOUTS, ids=lambda k: k["layout"])
def test_pettingzoo_seed(kwargs):
  parallel_seed_test(lambda: swarmnav.parallel_env(**kwargs))


def trace_of(tmp_path, seed, kwargs):
  """swarmnav eval's trial 0 of `seed`: its per-trial JSON fields and the trace's last row per robot."""
  out = tmp_path / f"e{seed}"
  out.mkdir()
  args = [BIN, "eval", "--method", "swarmnav", "--policy", POLICY, "--layout", kwargs["layout"],
          "--map", str(kwargs["map_size"]), "--robots", str(kwargs["robots"]), "--obstacles", str(kwargs["obstacles"]),
          "--trials", "1", "--seed", str(seed), "--threads", "1", "--json", str(out / "e.json"), "--trace", str(out / "t.csv")]
  subprocess.run(args, check=True, capture_output=True, cwd=ROOT, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
  import json
  trial = json.load(open(out / "e.json"))["per_trial"][0]
  last, rows = {}, {}
  with open(out / "t.csv") as f:
    for r in csv.DictReader(l for l in f if not l.startswith("#")):
      if r["kind"] == "robot":
        i = int(r["agent"][len("robot"):])
        last[i] = (float(r["time"]), float(r["x"]), float(r["y"]))
        rows.setdefault(i, []).append((r["x"], r["y"]))
  # A robot that arrived stays at rest on its goal: its arrival step is the first row from which its
  # position no longer changes (the trace's rows are steps 0, 1, ...).
  arrival = {}
  for i, path in rows.items():
    k = len(path) - 1
    while k > 0 and path[k - 1] == path[-1]:
      k -= 1
    arrival[i] = k
  return trial, last, arrival


@pytest.mark.parametrize("seed", [1000, 7])
@pytest.mark.parametrize("kwargs", LAYOUTS[:2], ids=lambda k: k["layout"])
def test_a_policy_episode_equals_swarmnav_eval(tmp_path, seed, kwargs):
  trial, last, arrival = trace_of(tmp_path, seed, kwargs)
  env = swarmnav.parallel_env(**kwargs)
  policy = swarmnav.Policy.load(POLICY)
  obs, _ = env.reset(seed=seed)
  while env.agents:
    obs, _, _, _, _ = env.step(policy.act(obs, env.agents))
  w = env.world
  assert w.status == trial["status"]
  assert w.steps * w.dt == pytest.approx(trial["time"], abs=1e-9)
  arrived = [s for s in w.arrival_steps if s is not None]
  assert len(arrived) == trial["arrived"]
  for i, step in enumerate(w.arrival_steps):
    if step is not None:
      assert step == arrival[i], (i, step, arrival[i])
  for i, (x, y) in enumerate(w.positions64):
    _, tx, ty = last[i]
    assert abs(x - tx) <= 5e-7 + 1e-12 and abs(y - ty) <= 5e-7 + 1e-12, (i, (x, y), (tx, ty))  # the trace's 6 decimals


def test_rewards_terminations_and_render():
  env = swarmnav.parallel_env(layout="circle", robots=4, map_size=5, render_mode="rgb_array")
  obs, _ = env.reset(seed=3)
  assert set(obs) == {f"robot_{i}" for i in range(4)}
  assert all(o.shape == (env.world.obs_dim,) and o.dtype == np.float32 for o in obs.values())
  history = {a: [] for a in env.possible_agents}
  ended = {}
  policy = swarmnav.Policy.load(POLICY)
  while env.agents:
    obs, rewards, term, trunc, _ = env.step(policy.act(obs, env.agents))
    for a, r in rewards.items():
      history[a].append(r)
      if term[a]:
        ended[a] = r
      assert not trunc[a]
  assert env.world.status == "success" and set(ended) == set(env.possible_agents)
  # Each robot's reward of its arrival step holds r_g = g of eq. (13): the largest reward of its episode,
  # and the same for all four (each arrives alone at its goal: the same r_rvo and r_ap there).
  for a, r in ended.items():
    assert r == max(history[a]) and r > 5.0
  assert len(set(ended.values())) == 1
  frame = env.render()
  assert frame.shape == (240, 240, 3) and frame.dtype == np.uint8
  assert (frame == (40, 90, 220)).all(axis=-1).sum() > 0  # the robots are drawn


@pytest.mark.parametrize("kwargs, fragment", [
    (dict(layout="maze"), "layout"),
    (dict(robots=-1), "robots"),
    (dict(robots=2.5), "robots"),
    (dict(map_size=-3), "map"),
    (dict(config="/nonexistent.yaml"), "/nonexistent.yaml"),
])
def test_bad_constructor_arguments_raise(kwargs, fragment):
  with pytest.raises(ValueError) as e:
    swarmnav.parallel_env(**kwargs)
  assert fragment in str(e.value)


def test_bad_actions_and_checkpoints_raise():
  env = swarmnav.parallel_env(robots=3, map_size=5)
  env.reset(seed=1)
  good = {a: np.zeros(2, np.float32) for a in env.agents}
  with pytest.raises(ValueError, match="not finite"):
    env.step({**good, "robot_0": np.array([np.nan, 0.0])})
  with pytest.raises(ValueError, match="expected shape"):
    env.step({**good, "robot_1": np.zeros(3)})
  with pytest.raises(ValueError, match="no action for robot_2"):
    env.step({"robot_0": good["robot_0"], "robot_1": good["robot_1"]})
  with pytest.raises(ValueError, match="unknown agent"):
    env.step({**good, "robot_9": good["robot_0"]})
  with pytest.raises(ValueError, match="seed"):
    env.reset(seed=-4)
  with pytest.raises(ValueError, match="nosuch.pt"):
    swarmnav.Policy.load("nosuch.pt")
  with pytest.raises(ValueError, match="obs"):
    swarmnav.Policy.load(POLICY).mean(np.zeros((2, 5), np.float32))


def test_single_robot_env_passes_gymnasiums_env_checker():
  from gymnasium.utils.env_checker import check_env
  env = swarmnav.SingleRobotEnv(layout="circle", robots=6, obstacles=2, map_size=8)
  check_env(env, skip_render_check=True)
  # The learner driven by the policy too: the same run as the parallel env of that seed.
  obs, _ = env.reset(seed=11)
  policy = swarmnav.Policy.load(POLICY)
  ended = False
  while not ended:
    obs, r, term, trunc, _ = env.step(policy.mean(obs[None, :])[0])
    ended = term or trunc
  par = swarmnav.parallel_env(layout="circle", robots=6, obstacles=2, map_size=8)
  o, _ = par.reset(seed=11)
  while "robot_0" in par.agents:
    o, *_ = par.step(policy.act(o, par.agents))
  # robot 0 acted alone in its batch in the single-agent run: its float sums differ from the batched
  # run in the last bits, so the two runs agree to within a millimetre, not bit for bit.
  np.testing.assert_allclose(env.world.positions64[0], par.world.positions64[0], atol=1e-3)


def test_vector_env_is_the_same_on_any_thread_count_and_seeded():
  runs = []
  for threads in (1, 2, 3):
    v = swarmnav.vector_env(num_worlds=4, robots=6, map_size=8, obstacles=2, threads=threads)
    assert v.observation_space.shape == (24, v.single_observation_space.shape[0])
    obs, info = v.reset(seed=5)
    assert obs in v.observation_space and info["active"].all()
    rng = np.random.default_rng(0)
    trace = []
    for _ in range(60):
      obs, r, term, trunc, info = v.step(rng.uniform(-1.5, 1.5, (24, 2)).astype(np.float32))
      trace.append((obs.copy(), r.copy(), term.copy(), trunc.copy()))
    runs.append(trace)
  for other in runs[1:]:
    for a, b in zip(runs[0], other):
      for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
  v = swarmnav.vector_env(num_worlds=4, robots=6, map_size=8, obstacles=2)
  first, _ = v.reset(seed=5)
  other, _ = v.reset(seed=6)
  assert not np.array_equal(first, other)


def test_vector_env_waiting_slots_and_same_step_autoreset():
  # Worlds of 4 robots in a 5 m circle driven by the shipped policy: robots arrive one by one and wait,
  # inactive, until the last one arrives; then the world starts its next episode in the same step.
  v = swarmnav.vector_env(num_worlds=2, robots=4, map_size=5)
  policy = swarmnav.Policy.load(POLICY)
  obs, info = v.reset(seed=3)
  waited = ended = 0
  for _ in range(400):
    act = np.zeros((v.num_envs, 2), np.float32)
    live = np.flatnonzero(info["active"])
    act[live] = policy.mean(obs[live])
    obs, r, term, trunc, info = v.step(act)
    waiting = ~info["active"]
    if waiting.any():
      waited += 1
      assert (obs[waiting] == 0).all() and (r[waiting & ~term & ~trunc] == 0).all()
    before = getattr(v, "_episodes_seen", 0)
    if "_final_obs" in info:
      done = info["_final_obs"]
      assert (info["final_obs"][done] != 0).any(axis=1).all()  # they ended on a real observation
    if v.episodes > before:  # a world's episode ended: its next one runs, all four robots active again
      ended += v.episodes - before
      v._episodes_seen = v.episodes
      assert any(info["active"][4 * w:4 * w + 4].all() and done[4 * w:4 * w + 4].any() for w in range(2))
    if ended >= 2:
      break
  assert waited > 0 and ended >= 2 and v.episodes >= 2


def test_vector_env_bad_arguments_raise():
  with pytest.raises(ValueError, match="num_worlds"):
    swarmnav.vector_env(num_worlds=0)
  with pytest.raises(ValueError, match="robots"):
    swarmnav.vector_env(robots=1.5)
  v = swarmnav.vector_env(num_worlds=2, robots=3, map_size=5)
  v.reset(seed=1)
  with pytest.raises(ValueError, match="expected shape"):
    v.step(np.zeros((5, 2), np.float32))
  with pytest.raises(ValueError, match="not finite"):
    v.step(np.full((6, 2), np.inf, np.float32))


MUJOCO_SCENES = ["models/scenes/real_random.xml", "models/scenes/real_circle_pedestrians.xml"]


@pytest.mark.parametrize("scene", MUJOCO_SCENES)
def test_mujoco_env_pettingzoo_api(scene):
  parallel_api_test(swarmnav.mujoco_parallel_env(scene), num_cycles=60)


@pytest.mark.parametrize("scene", MUJOCO_SCENES)
def test_mujoco_env_seed(scene):
  parallel_seed_test(lambda: swarmnav.mujoco_parallel_env(scene))


def test_mujoco_env_drives_the_cars_to_their_goals_with_the_policy():
  env = swarmnav.mujoco_parallel_env("models/scenes/real_random.xml")
  policy = swarmnav.Policy.load("models/policies/swarmnav_statics.pt")  # the scene's policy
  obs, _ = env.reset(seed=3)
  arrived = set()
  while env.agents:
    obs, rewards, term, trunc, _ = env.step(policy.act(obs, env.agents))
    arrived |= {a for a, t in term.items() if t}
    assert not any(trunc.values())
  assert arrived == {"car0", "car1", "car2", "car3"}
  assert env.time < 20.0  # the scene's time limit is 33.8 s


def test_mujoco_env_bad_arguments_raise():
  with pytest.raises(ValueError, match="nosuch.xml"):
    swarmnav.mujoco_parallel_env("nosuch.xml")
  with pytest.raises(ValueError, match="alpha"):
    swarmnav.mujoco_parallel_env("models/scenes/real_random.xml", options="perception/alpha=5")
  env = swarmnav.mujoco_parallel_env("models/scenes/real_random.xml")
  env.reset(seed=1)
  with pytest.raises(ValueError, match="not finite"):
    env.step({a: np.array([np.nan, 0.0]) for a in env.agents})


def test_mujoco_env_renders_the_cars():
  env = swarmnav.mujoco_parallel_env("models/scenes/real_random.xml", render_mode="rgb_array", width=320, height=240)
  policy = swarmnav.Policy.load("models/policies/swarmnav_statics.pt")
  obs, _ = env.reset(seed=3)
  first = env.render()
  for _ in range(30):  # 3 s
    obs, *_ = env.step(policy.act(obs, env.agents))
  later = env.render()
  assert first.shape == (240, 320, 3) and first.dtype == np.uint8
  blue = lambda f: (f[..., 2].astype(int) - f[..., 0] > 50) & (f[..., 2] > 120)  # the car shells
  assert blue(first).sum() > 20 and blue(later).sum() > 20
  assert (blue(first) != blue(later)).sum() > 20  # the cars drove
