add_executable(planners_test orca_test.cc rvo_test.cc pca_test.cc factory_test.cc registry_test.cc)
target_link_libraries(planners_test PRIVATE swarmnav_planners GTest::gtest_main)
gtest_discover_tests(planners_test)
# An extension's planner registered in main (toy-straight): every list of planner names shows it and the
# 2-D world runs it; with MuJoCo also the plugin and the scene generator. Its own binary: a registration
# must come before anything reads the registry.
add_executable(toy_planner_test toy_planner_test.cc)
target_link_libraries(toy_planner_test PRIVATE swarmnav_planners swarmnav_eval swarmnav_keys GTest::gtest)
if(TARGET swarmnav_plugin)
  target_link_libraries(toy_planner_test PRIVATE swarmnav_plugin swarmnav_sim)
  target_compile_definitions(toy_planner_test PRIVATE SWARMNAV_TEST_PLUGIN=1)
endif()
gtest_discover_tests(toy_planner_test)
