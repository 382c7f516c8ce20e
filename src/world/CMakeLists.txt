add_library(swarmnav_world STATIC world.cc scenario.cc spatial_grid.cc)
target_link_libraries(swarmnav_world PUBLIC swarmnav_core swarmnav_dist swarmnav_control)
