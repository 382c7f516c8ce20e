# A user's project with its own MJCF scene regressions, built against an installed SwarmNav:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<SwarmNav prefix> && cmake --build build && ctest --test-dir build
# The golden file was recorded with (from this folder):
#   swarmnav regress record --scenes two_cars.xml,models/scenes/real_random.xml --seeds 3 -o two_cars.golden.json
cmake_minimum_required(VERSION 3.22)
project(scene_regression_example LANGUAGES C)  # C: CMake then searches the multiarch dirs (mujoco)
find_package(SwarmNav 0.1 REQUIRED CONFIG)
enable_testing()
swarmnav_add_scene_regression(NAME two_cars GOLDEN two_cars.golden.json TOLERANCES tolerances.yaml)
