# MuJoCo side: clear-error model loading, the URDF -> MJCF car generator, the scene generator and its
# YAML spec reader, the scene's <custom> configuration, LiDAR ring reading, the pedestrian driver and
# stepping health checks.
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom reports parse errors through it (car_spec.cc)
add_library(swarmnav_sim STATIC
  mj_model.cc mjcf_text.cc custom_section.cc car_spec.cc car_mjcf.cc scene.cc scene_spec_yaml.cc scene_config.cc
  lidar.cc lidar_caster.cc pedestrian_driver.cc step_check.cc)
target_link_libraries(swarmnav_sim PUBLIC mujoco::mujoco swarmnav_keys swarmnav_planners swarmnav_world swarmnav_core
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge yaml-cpp)
