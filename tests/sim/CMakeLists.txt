# MuJoCo model and scene regression tests (models/, src/sim). Scenes step for 10 s each, so the scene
# tests are one ctest entry per scene and run in parallel with ctest -j.
add_executable(sim_test
  loader_test.cc models_test.cc scene_spec_test.cc lidar_test.cc lidar_caster_test.cc car_dynamics_test.cc
  pedestrian_test.cc scene_keys_written_test.cc ${PROJECT_SOURCE_DIR}/tests/support/inert_engine_plugin.cc)
target_link_libraries(sim_test PRIVATE swarmnav_sim GTest::gtest_main)
target_compile_definitions(sim_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sim_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)
