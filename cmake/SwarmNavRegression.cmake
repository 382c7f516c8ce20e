# swarmnav_add_scene_regression(NAME <test name> GOLDEN <golden.json> [TOLERANCES <tol.yaml>] [THREADS <n>])
#
# Adds one ctest that re-runs a golden file of `swarmnav regress record` with `swarmnav regress check`:
# it passes when every scene x seed still holds, fails on a regression (exit 1) and on bad or changed
# inputs (exit 2: a scene or checkpoint edited since recording; re-record with `regress check --update`).
# JUnit XML goes to ${CMAKE_CURRENT_BINARY_DIR}/<NAME>.junit.xml, one testcase per scene x seed.
# Relative paths are taken from the calling CMakeLists.txt's folder. Needs the executable target
# SwarmNav::swarmnav: find_package(SwarmNav) defines it (installed tree), as does SwarmNav's own build.
function(swarmnav_add_scene_regression)
  cmake_parse_arguments(ARG "" "NAME;GOLDEN;TOLERANCES;THREADS" "" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "swarmnav_add_scene_regression: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_NAME OR NOT ARG_GOLDEN)
    message(FATAL_ERROR "swarmnav_add_scene_regression: NAME and GOLDEN are required")
  endif()
  if(NOT TARGET SwarmNav::swarmnav)
    message(FATAL_ERROR "swarmnav_add_scene_regression: target SwarmNav::swarmnav not found (find_package(SwarmNav) first)")
  endif()
  get_filename_component(golden "${ARG_GOLDEN}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${golden}")
    message(FATAL_ERROR "swarmnav_add_scene_regression(${ARG_NAME}): GOLDEN ${golden} not found")
  endif()
  set(command $<TARGET_FILE:SwarmNav::swarmnav> regress check "${golden}"
      --junit "${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.junit.xml")
  if(ARG_TOLERANCES)
    get_filename_component(tolerances "${ARG_TOLERANCES}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND command --tolerance-file "${tolerances}")
  endif()
  if(ARG_THREADS)
    list(APPEND command --threads ${ARG_THREADS})
  endif()
  add_test(NAME ${ARG_NAME} COMMAND ${command})
  # One BLAS thread: the learned policy's results do not depend on the machine's core count.
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS swarmnav_regress ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endfunction()
