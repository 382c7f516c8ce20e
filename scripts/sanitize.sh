#!/usr/bin/env bash
# ASan + UBSan build of everything (torch, MuJoCo, renderer, MPI on) in build-sanitize/, then the whole
# ctest suite under it. Not part of CI (about 3x the normal build and test time). Any sanitizer report
# fails the run: UBSan halts on its first finding, ASan on an error; leak checking is off because
# libtorch, OSMesa and OpenMPI keep process-lifetime allocations that LeakSanitizer reports.
# Usage: scripts/sanitize.sh [ctest args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
dir=${SWARMNAV_SANITIZE_DIR:-$root/build-sanitize}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
start=$(date +%s)
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$dir" -j "$(nproc)"
built=$(date +%s)
export OPENBLAS_NUM_THREADS=1
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_odr_violation=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$dir"
status=0
# The Python tests that load the instrumented libraries into the system's (uninstrumented) python need
# the sanitizer runtimes loaded first; python.pip_install builds its own, uninstrumented module.
hosted='^python\.(engine_plugin|envs|examples)$'
ctest --output-on-failure -j "$(nproc)" -E "$hosted" "$@" || status=$?
LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)" \
  ctest --output-on-failure -j "$(nproc)" -R "$hosted" "$@" || status=$?
end=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((end - built)) s, exit $status" >&2
exit $status
