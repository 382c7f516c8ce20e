# MuJoCo hosts of a user's own, in C and in C++, built against an installed SwarmNav:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<SwarmNav prefix> && cmake --build build && ctest --test-dir build
# Each runs the installed random scene with the ORCA brain and must bring every car to its goal.
cmake_minimum_required(VERSION 3.22)
project(swarmnav_clients LANGUAGES C CXX)
find_package(SwarmNav 0.1 REQUIRED CONFIG)
add_executable(c_client c_client.c)
target_link_libraries(c_client PRIVATE SwarmNav::mujoco_plugin)
add_executable(cpp_client cpp_client.cc)
target_compile_features(cpp_client PRIVATE cxx_std_17)
target_link_libraries(cpp_client PRIVATE SwarmNav::mujoco_plugin)
enable_testing()
add_test(NAME c_client COMMAND c_client ${SwarmNav_DATA_DIR}/models/scenes/real_random.xml)
add_test(NAME cpp_client COMMAND cpp_client ${SwarmNav_DATA_DIR}/models/scenes/real_random.xml 2)
