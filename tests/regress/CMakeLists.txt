# swarmnav regress: the comparison, tolerance and golden-file code (GoogleTest), the command end to end
# (regress_cli.sh), an installed prefix with the example project's CTest function (install_example.sh),
# and the project's own MJCF scene regressions through that function: the four real-world scenes with
# ORCA and with each scene's policy, seeds 1-3 (golden files here; re-record after a deliberate change
# with `swarmnav regress check tests/regress/<file> --update`, see tests/regress/README.md).
add_executable(regress_test regress_test.cc)
target_link_libraries(regress_test PRIVATE swarmnav_regress swarmnav_core GTest::gtest_main)
gtest_discover_tests(regress_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS regress)

foreach(case record_check collision drift scene_edited update_keeps_paths bad_input)
  add_test(NAME regress.cli.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regress_cli.sh $<TARGET_FILE:swarmnav>
           ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(regress.cli.${case} PROPERTIES LABELS regress ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endforeach()
add_test(NAME regress.install_example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(regress.install_example PROPERTIES LABELS regress ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

swarmnav_add_scene_regression(NAME regress.realworld_orca GOLDEN realworld_orca.golden.json)
if(SWARMNAV_WITH_TORCH)
  swarmnav_add_scene_regression(NAME regress.realworld_policy GOLDEN realworld_policy.golden.json)
endif()
