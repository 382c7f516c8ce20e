add_executable(eval_test evaluation_test.cc report_test.cc sensing_test.cc train_log_test.cc)
target_link_libraries(eval_test PRIVATE swarmnav_eval GTest::gtest_main)
target_compile_definitions(eval_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(eval_test)
