# The MPI job as a job of one process, and the byte encoding of results between ranks.
add_executable(dist_test dist_test.cc)
target_link_libraries(dist_test PRIVATE swarmnav_dist GTest::gtest_main)
gtest_discover_tests(dist_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS dist)
