add_executable(core_test vec2_test.cc velocity_obstacle_test.cc observation_test.cc goal_region_test.cc reward_test.cc config_test.cc input_test.cc
  config_table_test.cc
  worker_pool_test.cc)
target_link_libraries(core_test PRIVATE swarmnav_core GTest::gtest_main)
target_compile_definitions(core_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(core_test)
