#!/usr/bin/env bash
# install_example.sh BUILD_DIR ROOT: `cmake --install` into a fresh prefix, then the example project
# plugin/examples/scene_regression configures against it (find_package(SwarmNav)), and its ctest (one
# swarmnav_add_scene_regression) passes with the installed swarmnav and installed models; the pkg-config
# file points into the prefix. The C and C++ client examples (plugin/examples/clients) build against
# the prefix and drive the installed scene. The installed swarmnav reads the installed data: editing
# the installed copy of a scene makes its check exit 2.
set -uo pipefail
build=$1; root=$2
p=$(mktemp -d)
trap 'rm -rf "$p"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
unset SWARMNAV_ROOT
cmake --install "$build" --prefix "$p/prefix" >/dev/null || fail "cmake --install"
for f in bin/swarmnav lib/libswarmnav_mujoco.so include/swarmnav/swarmnav_mujoco.h lib/cmake/SwarmNav/SwarmNavConfig.cmake \
         lib/cmake/SwarmNav/SwarmNavRegression.cmake lib/pkgconfig/swarmnav_mujoco.pc share/swarmnav/models/scenes/real_random.xml; do
  [ -e "$p/prefix/$f" ] || fail "not installed: $f"
done
flags=$(PKG_CONFIG_PATH="$p/prefix/lib/pkgconfig" pkg-config --cflags --libs swarmnav_mujoco) || fail "pkg-config"
grep -qF -- "-I$p/prefix/lib/pkgconfig/../../include" <<<"$flags" || fail "pkg-config include dir: $flags"
cmake -S "$root/plugin/examples/scene_regression" -B "$p/example" -DCMAKE_PREFIX_PATH="$p/prefix" >"$p/configure.log" 2>&1 ||
  { cat "$p/configure.log"; fail "configure the example"; }
ctest --test-dir "$p/example" --output-on-failure >"$p/ctest.log" 2>&1 || { cat "$p/ctest.log"; fail "the example's ctest"; }
grep -q "100% tests passed" "$p/ctest.log" || fail "example ctest: $(cat "$p/ctest.log")"
[ "$(grep -c '<testcase ' "$p/example/two_cars.junit.xml")" -eq 6 ] || fail "expected 6 testcases (2 scenes x 3 seeds)"
# The C and C++ hosts of plugin/examples/clients, built with find_package(SwarmNav), run the installed
# scene through the installed library; the C one again built with the pkg-config flags alone.
# The clients are built with the tree's own compile and link flags (a sanitizer build's library needs
# its runtime in the host too).
cxxflags=$(sed -n 's/^CMAKE_CXX_FLAGS:STRING=//p' "$build/CMakeCache.txt")
ldflags=$(sed -n 's/^CMAKE_EXE_LINKER_FLAGS:STRING=//p' "$build/CMakeCache.txt")
cmake -S "$root/plugin/examples/clients" -B "$p/clients" -DCMAKE_PREFIX_PATH="$p/prefix" \
  -DCMAKE_C_FLAGS="$cxxflags" -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" >"$p/clients.log" 2>&1 &&
  cmake --build "$p/clients" >>"$p/clients.log" 2>&1 || { cat "$p/clients.log"; fail "build the client examples"; }
ctest --test-dir "$p/clients" --output-on-failure >"$p/clients_ctest.log" 2>&1 || { cat "$p/clients_ctest.log"; fail "the clients' ctest"; }
grep -q "100% tests passed, 0 tests failed out of 2" "$p/clients_ctest.log" || fail "clients ctest: $(cat "$p/clients_ctest.log")"
cc "$root/plugin/examples/clients/c_client.c" $cxxflags $flags $ldflags -o "$p/c_client_pc" || fail "cc with the pkg-config flags"
out=$(LD_LIBRARY_PATH="$p/prefix/lib" "$p/c_client_pc" "$p/prefix/share/swarmnav/models/scenes/real_random.xml" 2>&1) ||
  fail "the pkg-config-built client: $out"
grep -q '"schema":"swarmnav.capi.metrics"' <<<"$out" || fail "no metrics JSON: $out"
grep -q '"arrived":4' <<<"$out" || fail "not every car arrived: $out"
echo '<!-- edited -->' >> "$p/prefix/share/swarmnav/models/scenes/real_random.xml"
out=$(cd "$root/plugin/examples/scene_regression" && "$p/prefix/bin/swarmnav" regress check two_cars.golden.json 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -qF "changed since recording" <<<"$out" || fail "installed data not used (rc $rc): $out"
# The installed swarmnav trains with the installed training module (P/lib/libswarmnav_train.so).
if [ -e "$build/lib/libswarmnav_train.so" ]; then
  [ -e "$p/prefix/lib/libswarmnav_train.so" ] || fail "not installed: lib/libswarmnav_train.so"
  out=$(cd "$p" && "$p/prefix/bin/swarmnav" train --config "$root/tests/mpi/tiny_train.yaml" --out run --seed 2 --threads 1 --quiet 2>&1) ||
    fail "installed train: $out"
  [ -e "$p/run/final.pt" ] || fail "installed train wrote no final.pt"
fi
exit 0
