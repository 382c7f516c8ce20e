# swarmnav regress (above the plugin): golden metrics of seeded MuJoCo rollouts, their comparison with
# tolerances, JUnit output.
add_library(swarmnav_regress STATIC golden.cc compare.cc junit.cc regress.cc)
target_include_directories(swarmnav_regress PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_definitions(swarmnav_regress PRIVATE SWARMNAV_VERSION="${PROJECT_VERSION}")
target_link_libraries(swarmnav_regress PUBLIC swarmnav_plugin swarmnav_eval PRIVATE swarmnav_core yaml-cpp
  nlohmann_json::nlohmann_json)
