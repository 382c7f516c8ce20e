# The MuJoCo plugin: configuration parsing, the car in the loop, host isolation, the C ABI, and short
# rollouts of the real-world scenes (models/scenes/real_*.xml) with fixed seeds.
add_executable(plugin_test plugin_config_test.cc brain_test.cc host_test.cc rollout_test.cc
  ${PROJECT_SOURCE_DIR}/tests/support/engine_plugin_planners.cc)  # orca, rvo, pca: no policy here
target_link_libraries(plugin_test PRIVATE swarmnav_plugin GTest::gtest_main)
target_compile_definitions(plugin_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(plugin_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugin)
# The shipped policy in the loop, the C ABI and the MuJoCo back-end of the trainer (the test of
# MujocoVecEnv trains, so this binary links swarmnav_train and libtorch; plugin_test starts without it).
if(SWARMNAV_WITH_TORCH)
  add_executable(plugin_policy_test policy_rollout_test.cc c_api_test.cc mujoco_vec_env_test.cc)
  target_link_libraries(plugin_policy_test PRIVATE swarmnav_plugin_policy swarmnav_train swarmnav_capi
                        nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(plugin_policy_test PRIVATE ${TORCH_INCLUDE_DIRS})
  target_compile_definitions(plugin_policy_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(plugin_policy_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugin ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()
if(NOT SWARMNAV_WITH_TORCH)
  add_executable(plugin_capi_test c_api_test.cc)
  target_link_libraries(plugin_capi_test PRIVATE swarmnav_plugin swarmnav_capi nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(plugin_capi_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(plugin_capi_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugin)
endif()
