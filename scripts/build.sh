#!/usr/bin/env bash
# Configures and builds SwarmNav (Release) into build/. Extra arguments go to CMake's configure step.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SWARMNAV_BUILD_DIR:-$root/build}
jobs=${SWARMNAV_JOBS:-$(nproc)}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# Configure when there is no build tree yet, or when an earlier configure stopped half-way (a cache but
# no build files, e.g. a dependency was missing then).
if [ ! -f "$build/CMakeCache.txt" ] || { [ ! -f "$build/build.ninja" ] && [ ! -f "$build/Makefile" ]; }; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >"$build.configure.log" 2>&1 \
    || { cat "$build.configure.log" >&2; exit 1; }
elif [ $# -gt 0 ]; then
  cmake -S "$root" -B "$build" "$@" >/dev/null
fi
# Progress lines are dropped; warnings and errors stay. pipefail keeps cmake's exit status.
cmake --build "$build" -j "$jobs" 2>&1 | sed -E '/^\[[0-9]+\/[0-9]+\] /d'
# The Python package (build/python/swarmnav) in the project's Python environment: a .pth file that puts
# the build's package directory on .venv's path, so `import swarmnav` works there (python/CMakeLists.txt).
venv=${SWARMNAV_VENV:-$root/.venv}
if [ -d "$build/python/swarmnav" ] && [ -x "$venv/bin/python" ]; then
  site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
  want="$build/python"
  [ "$(cat "$site/swarmnav-build.pth" 2>/dev/null)" = "$want" ] || echo "$want" > "$site/swarmnav-build.pth"
fi
