add_executable(planners_test orca_test.cc rvo_test.cc pca_test.cc factory_test.cc)
target_link_libraries(planners_test PRIVATE swarmnav_planners GTest::gtest_main)
gtest_discover_tests(planners_test)
