# libFuzzer targets (clang only; SWARMNAV_BUILD_FUZZ, used by scripts/fuzz.sh, never in CI): the YAML
# config reader, the checkpoint sidecar reader, the torch-free checkpoint archive reader and the scene
# <custom> key reader. The readers' sources
# are compiled in directly so that no torch or MuJoCo build is needed; the whole build carries
# -fsanitize=address,fuzzer-no-link (scripts/fuzz.sh), the targets link -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWARMNAV_BUILD_FUZZ needs clang (CXX=clang++)")
endif()
set(root ${PROJECT_SOURCE_DIR})
add_executable(fuzz_config fuzz_config.cc ${root}/src/policy/policy_config.cc)
target_link_libraries(fuzz_config PRIVATE swarmnav_core yaml-cpp)
add_executable(fuzz_sidecar fuzz_sidecar.cc ${root}/src/policy/checkpoint.cc ${root}/src/policy/policy_config.cc)
target_link_libraries(fuzz_sidecar PRIVATE swarmnav_eval swarmnav_core yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
add_executable(fuzz_torch_archive fuzz_torch_archive.cc ${root}/src/policy/torch_archive.cc)
target_link_libraries(fuzz_torch_archive PRIVATE swarmnav_core)
add_executable(fuzz_custom_keys fuzz_custom_keys.cc ${root}/plugin/plugin_config.cc)
target_link_libraries(fuzz_custom_keys PRIVATE swarmnav_keys swarmnav_onboard swarmnav_perception swarmnav_control swarmnav_planners swarmnav_core)
# The golden and tolerance readers need MuJoCo's headers only (plugin/rollout.h's types), not its library.
find_path(SWARMNAV_FUZZ_MUJOCO_INCLUDE mujoco/mujoco.h HINTS ${root}/.venv/lib/python3.11/site-packages/mujoco/include)
add_executable(fuzz_golden fuzz_golden.cc ${root}/src/regress/golden.cc ${root}/src/regress/compare.cc)
target_include_directories(fuzz_golden PRIVATE ${SWARMNAV_FUZZ_MUJOCO_INCLUDE})
target_link_libraries(fuzz_golden PRIVATE swarmnav_eval swarmnav_core yaml-cpp nlohmann_json::nlohmann_json)
foreach(t fuzz_config fuzz_sidecar fuzz_torch_archive fuzz_custom_keys fuzz_golden)
  target_include_directories(${t} PRIVATE ${root}/src ${root})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address)
endforeach()
