add_executable(keys_test scene_keys_test.cc)
target_link_libraries(keys_test PRIVATE swarmnav_keys swarmnav_onboard GTest::gtest_main)
gtest_discover_tests(keys_test)
