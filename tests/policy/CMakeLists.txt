# One binary (it links libtorch, which is slow to link and to start).
add_executable(policy_test policy_test.cc)
target_link_libraries(policy_test PRIVATE swarmnav_train GTest::gtest_main)
target_include_directories(policy_test PRIVATE ${TORCH_INCLUDE_DIRS})
target_compile_definitions(policy_test PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(policy_test DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
# Checkpoint integrity (hashes, shapes, a cut-off write) and SIGKILLs at random instants of a run.
foreach(script checkpoint_integrity kill_train train_module)
  add_test(NAME policy.${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh $<TARGET_FILE:swarmnav> ${PROJECT_SOURCE_DIR})
  set_tests_properties(policy.${script} PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" TIMEOUT 180)
endforeach()
