# Ackermann controller: holonomic velocity command → feasible (speed, steering) → wheel/knuckle targets.
add_library(swarmnav_control STATIC ackermann_params.cc ackermann_geometry.cc ackermann_controller.cc)
target_link_libraries(swarmnav_control PUBLIC swarmnav_core)
