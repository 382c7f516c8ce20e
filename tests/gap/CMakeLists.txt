add_executable(gap_test gap_test.cc)
target_link_libraries(gap_test PRIVATE swarmnav_gap swarmnav_plugin GTest::gtest_main)
target_compile_definitions(gap_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gap_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gap)
