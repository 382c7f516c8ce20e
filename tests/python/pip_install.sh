#!/usr/bin/env bash
# pip_install.sh PYTHON ROOT: `pip install ROOT` into a fresh virtual environment builds the package
# swarmnav (pyproject.toml: scikit-build-core, the CMake tree's module only); outside the repository it
# imports, runs a policy episode of the 2-D world as swarmnav eval's seed 1000 does (success in 107
# steps), and its import registers the engine plugin for the mujoco bindings (a shipped scene steps).
set -uo pipefail
python=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
"$python" -m venv "$d/venv" || fail "venv"
"$d/venv/bin/pip" install -q --disable-pip-version-check "$root" >"$d/pip.log" 2>&1 || { tail -20 "$d/pip.log"; fail "pip install"; }
cd "$d" || exit 1
out=$(OPENBLAS_NUM_THREADS=1 "$d/venv/bin/python" - <<PY 2>&1
import mujoco, swarmnav
assert swarmnav.__file__.startswith("$d/venv/"), swarmnav.__file__
env = swarmnav.parallel_env(layout="circle", robots=10, obstacles=5, map_size=10)
obs, _ = env.reset(seed=1000)
policy = swarmnav.Policy.load("models/policies/swarmnav.pt")
while env.agents:
    obs, *_ = env.step(policy.act(obs, env.agents))
m = mujoco.MjModel.from_xml_path("$root/models/scenes/real_random.xml")
d = mujoco.MjData(m)
while d.time < 1.0:
    mujoco.mj_step(m, d)
print("episode", env.world.status, env.world.steps, "mujoco", m.nplugin)
PY
) || fail "the installed package: $out"
grep -qF "episode success 107 mujoco 1" <<<"$out" || fail "unexpected: $out"
exit 0
