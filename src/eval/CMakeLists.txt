add_library(swarmnav_eval STATIC evaluation.cc report.cc output_schema.cc train_log.cc)
target_link_libraries(swarmnav_eval PUBLIC swarmnav_planners swarmnav_dist Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
