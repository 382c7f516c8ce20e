# swarmnav gap (above the plugin): the same episodes in the 2-D world and in MuJoCo, side by side.
add_library(swarmnav_gap STATIC gap_study.cc)
target_include_directories(swarmnav_gap PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmnav_gap PUBLIC swarmnav_plugin swarmnav_eval PRIVATE swarmnav_plot nlohmann_json::nlohmann_json)
