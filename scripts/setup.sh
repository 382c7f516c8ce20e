#!/usr/bin/env bash
# Installs the Debian 12 packages SwarmNav needs (apt-get) and the project's Python environment .venv/
# (requirements.txt: MuJoCo 3 among it). Idempotent; quiet when everything is present.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libnanoflann-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libqhull-dev liburdfdom-dev python3-venv
  libosmesa6-dev libcairo2-dev ffmpeg
  libtorch-dev libopenblas0-pthread
  libssl-dev libxml2-utils
  libopenmpi-dev openmpi-bin
)
# scripts/fuzz.sh needs clang and its libFuzzer runtime; nothing else does (CI stays without them).
[ "${1:-}" = --fuzz ] && PKGS+=(clang libclang-rt-14-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq >/dev/null
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "setup: done" >&2
fi

# The Python environment: made once, refilled whenever requirements.txt changes (its hash is kept in
# .venv/requirements.sha256). The build finds MuJoCo's library and headers in its mujoco package.
root=$(cd "$(dirname "$0")/.." && pwd)
venv=${SWARMNAV_VENV:-$root/.venv}
want=$(sha256sum "$root/requirements.txt" | cut -d' ' -f1)
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$venv/requirements.sha256" 2>/dev/null)" != "$want" ]; then
  echo "setup: filling $venv from requirements.txt" >&2
  [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$root/requirements.txt"
  echo "$want" > "$venv/requirements.sha256"
fi
