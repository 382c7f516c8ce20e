add_executable(render_test ${PROJECT_SOURCE_DIR}/tests/support/inert_engine_plugin.cc renderer_test.cc video_writer_test.cc recorder_test.cc replay_test.cc
  scene_plot_data_test.cc)
target_link_libraries(render_test PRIVATE swarmnav_render GTest::gtest_main)
target_compile_definitions(render_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_test DISCOVERY_TIMEOUT 60)
