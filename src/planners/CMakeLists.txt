add_library(swarmnav_planners STATIC
  planner.cc registry.cc builtin_planners.cc factory.cc linear_program.cc orca_planner.cc sampled_obstacle.cc rvo_planner.cc pca_planner.cc)
target_link_libraries(swarmnav_planners PUBLIC swarmnav_world)
