"""SwarmNav's engine plugin in a host nobody here wrote: the official `mujoco` Python bindings.

The library is loaded with mujoco.mj_loadPluginLibrary, each shipped real-world scene is loaded as
MJCF and stepped with plain mujoco.mj_step. Checked: every car reaches its goal without a collision on
the scenes' seeds; the cars' measured poses equal `swarmnav rollout`'s trajectories.csv for the same
seed (to the CSV's 6 printed decimals: the same arithmetic, bit for bit in the C++ tests); two MjData of
one model on two Python threads give the runs they give one after the other; a mujoco.Renderer frame
(OSMesa) shows the cars; bad plugin configuration fails naming the attribute.

Run by ctest (tests/python/CMakeLists.txt) with SWARMNAV_PLUGIN_LIB, SWARMNAV_BIN and SWARMNAV_ROOT set.
"""
import csv
import os
import re
import subprocess
import threading

import mujoco
import numpy as np
import pytest

ROOT = os.environ.get("SWARMNAV_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
LIB = os.environ.get("SWARMNAV_PLUGIN_LIB", os.path.join(ROOT, "build", "lib", "libswarmnav_mujoco.so"))
BIN = os.environ.get("SWARMNAV_BIN", os.path.join(ROOT, "build", "bin", "swarmnav"))
SCENES = ["real_random", "real_corridor", "real_circle_static", "real_circle_pedestrians"]
SEEDS = [1, 2]  # successes of every scene in media/realworld_swarmnav.csv (its only failure: circle_static 10)

mujoco.mj_loadPluginLibrary(LIB)


def scene_path(name):
  return os.path.join(ROOT, "models", "scenes", name + ".xml")


def custom_numbers(model, key):
  i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, key)
  assert i >= 0, key
  return np.array(model.numeric_data[model.numeric_adr[i]:model.numeric_adr[i] + model.numeric_size[i]])


def custom_text(model, key):
  i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TEXT, key)
  assert i >= 0, key
  adr, size = model.text_adr[i], model.text_size[i]
  return bytes(model.text_data[adr:adr + size]).split(b"\0")[0].decode()


class Run:
  """One seeded run of a scene in a fresh MjData, stepped with mj_step."""

  def __init__(self, model, seed):
    self.m = model
    self.d = mujoco.MjData(model)
    self.d.plugin_state[model.plugin_stateadr[0]] = seed  # the plugin's run seed
    mujoco.mj_resetData(model, self.d)
    self.cars = custom_text(model, "swarmnav/agents").split()
    self.goals = [custom_numbers(model, "swarmnav/goal/" + c) for c in self.cars]
    self.goal_radius = float(custom_numbers(model, "swarmnav/goal_radius")[0])
    self.time_limit = float(custom_numbers(model, "swarmnav/time_limit")[0])
    self.chassis = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, c + "_chassis") for c in self.cars]
    self.imu = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, c + "_imu") for c in self.cars]
    self.car_root = {model.body_rootid[b]: i for i, b in enumerate(self.chassis)}
    self.collided = set()
    self.poses = {}  # (time in ms, car) -> measured position at that control instant

  def record(self):
    """The IMU sites' positions now, at every 0.1 s control instant (what the rollout CSV rows hold)."""
    t = self.d.time
    k = round(t * 10)
    if abs(t - k / 10) < 1e-9:
      mujoco.mj_kinematics(self.m, self.d)  # positions of the current qpos (no plugin call)
      for i, car in enumerate(self.cars):
        self.poses[(k * 100, car)] = self.d.site_xpos[self.imu[i]][:2].copy()

  def note_contacts(self):
    m, d = self.m, self.d
    for c in d.contact[: d.ncon]:
      g = (c.geom[0], c.geom[1])
      for side in range(2):
        agent = self.car_root.get(m.body_rootid[m.geom_bodyid[g[side]]])
        other = g[1 - side]
        if agent is None or m.geom_type[other] == mujoco.mjtGeom.mjGEOM_PLANE:
          continue
        if self.car_root.get(m.body_rootid[m.geom_bodyid[other]]) == agent:
          continue
        self.collided.add(self.cars[agent])

  def run(self, until=None, record=False):
    end = self.time_limit if until is None else until
    while self.d.time < end - 1e-9:
      if record:
        self.record()
      mujoco.mj_step(self.m, self.d)
      self.note_contacts()
    return self

  def at_goal(self):
    return [np.linalg.norm(self.d.xpos[b][:2] - g) <= self.goal_radius for b, g in zip(self.chassis, self.goals)]


def rollout_rows(tmp_path, scene, seed):
  out = tmp_path / f"{os.path.basename(scene)}_{seed}"
  subprocess.run([BIN, "rollout", scene, "--seed", str(seed), "--out", str(out)], check=True,
                 capture_output=True, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
  rows = {}
  with open(out / "trajectories.csv") as f:
    for r in csv.DictReader(l for l in f if not l.startswith("#")):
      if r["kind"] == "car":
        rows[(round(float(r["time"]) * 1000), r["agent"])] = (float(r["x"]), float(r["y"]))
  return rows


@pytest.mark.parametrize("name", SCENES)
def test_scene_reaches_every_goal_and_equals_the_rollout(name, tmp_path):
  scene = scene_path(name)
  model = mujoco.MjModel.from_xml_path(scene)
  assert model.nplugin == 1
  for seed in SEEDS:
    rows = rollout_rows(tmp_path, scene, seed)
    end = max(t for t, _ in rows) / 1000
    run = Run(model, seed).run(until=end + 1e-6, record=True)
    compared = 0
    for key, (x, y) in rows.items():
      assert key in run.poses, key
      px, py = run.poses[key]
      assert abs(px - x) <= 5e-7 + 1e-12 and abs(py - y) <= 5e-7 + 1e-12, (name, seed, key, (px, py), (x, y))
      compared += 1
    assert compared >= 4 * 30  # at least 3 s of four cars
    run.run()  # on to the scene's time limit
    assert all(run.at_goal()), (name, seed, run.at_goal())
    assert not run.collided, (name, seed, run.collided)


def test_two_data_of_one_model_on_two_threads_equal_sequential_runs():
  model = mujoco.MjModel.from_xml_path(scene_path("real_circle_pedestrians"))
  sequential = [Run(model, s).run(until=5.0).d.qpos.copy() for s in (1, 2)]
  assert not np.array_equal(sequential[0], sequential[1])  # different seeds, different runs
  runs = [Run(model, s) for s in (1, 2)]
  threads = [threading.Thread(target=r.run, kwargs={"until": 5.0}) for r in runs]
  for t in threads:
    t.start()
  for t in threads:
    t.join()
  for r, q in zip(runs, sequential):
    np.testing.assert_array_equal(r.d.qpos, q)


def test_a_rendered_frame_shows_the_cars_away_from_their_starts():
  if os.environ.get("MUJOCO_GL") != "osmesa":
    pytest.skip("MUJOCO_GL=osmesa not set")
  model = mujoco.MjModel.from_xml_path(scene_path("real_random"))
  run = Run(model, 1)
  mujoco.mj_forward(model, run.d)
  cam = mujoco.MjvCamera()
  cam.type = mujoco.mjtCamera.mjCAMERA_FREE
  cam.lookat[:] = (0, 0, 0)
  cam.distance, cam.elevation, cam.azimuth = 9.0, -90.0, 90.0
  with mujoco.Renderer(model, 240, 320) as r:
    r.update_scene(run.d, cam)
    before = r.render().copy()
    run.run(until=4.0)
    r.update_scene(run.d, cam)
    after = r.render().copy()
  def blue(img):  # the car shells (rgba 0.2 0.45 0.85, lit): blue well above red; nothing else is
    img = img.astype(int)
    return (img[..., 2] - img[..., 0] > 50) & (img[..., 2] > 120)
  assert blue(before).sum() > 40 and blue(after).sum() > 40  # the cars are in the frame
  assert (blue(before) != blue(after)).sum() > 40  # and they drove


def with_config(name, config):
  xml = open(scene_path(name)).read()
  xml = xml.replace('<instance name="swarmnav"/>', f'<instance name="swarmnav">{config}</instance>')
  return xml


@pytest.mark.parametrize("config, fragment", [
    ('<config key="lidar/rays" value="0"/>', "lidar/rays"),
    ('<config key="planner" value="nonsense"/>', "nonsense"),
    ('<config key="policy" value="/nonexistent/p.pt"/>', "/nonexistent/p.pt"),
    ('<config key="agents" value="car0 car1 car2 car3 car9"/>', "car9"),
])
def test_bad_configuration_fails_naming_it(config, fragment):
  # MuJoCo's compiler already creates the plugin (it makes an mjData of its own): the model does not load.
  with pytest.raises(ValueError) as e:
    mujoco.MjModel.from_xml_string(with_config("real_random", config))
  assert fragment in str(e.value)
  assert "plugin swarmnav.swarm instance 'swarmnav'" in str(e.value)


def test_an_unknown_attribute_fails_at_model_load():
  with pytest.raises(ValueError) as e:
    mujoco.MjModel.from_xml_string(with_config("real_random", '<config key="lidar/rayz" value="8"/>'))
  assert "lidar/rayz" in str(e.value)
