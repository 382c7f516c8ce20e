# The SwarmNav MuJoCo plugin (included by the top-level CMakeLists.txt when MuJoCo is found).
#   swarmnav_plugin      static: config, per-car stack, brain, the MuJoCo seam (mujoco_host.cc), rollouts
#   swarmnav_mujoco      shared: libswarmnav_mujoco.so, the C ABI of swarmnav_mujoco.h
add_library(swarmnav_plugin STATIC
  plugin_config.cc swarm_brain.cc planner_factory.cc mujoco_host.cc rollout.cc)
target_include_directories(swarmnav_plugin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmnav_plugin PUBLIC swarmnav_onboard swarmnav_keys swarmnav_sim swarmnav_perception swarmnav_control swarmnav_planners
  swarmnav_core swarmnav_dist PRIVATE swarmnav_eval nlohmann_json::nlohmann_json)

add_library(swarmnav_mujoco SHARED c_api.cc)
target_link_libraries(swarmnav_mujoco PRIVATE swarmnav_plugin nlohmann_json::nlohmann_json PUBLIC mujoco::mujoco)
target_include_directories(swarmnav_mujoco PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The learned policy in the plugin (torch-free: src/policy reads checkpoints without libtorch, only its
# training module links it): swarmnav_plugin_policy holds the factory that loads
# the scene's checkpoint; libswarmnav_mujoco.so and the CLI use it.
if(TARGET swarmnav_policy)
  add_library(swarmnav_plugin_policy STATIC policy_factory.cc mujoco_vec_env.cc)
  target_link_libraries(swarmnav_plugin_policy PUBLIC swarmnav_plugin swarmnav_policy)
  target_link_libraries(swarmnav_mujoco PRIVATE swarmnav_plugin_policy)
  target_compile_definitions(swarmnav_mujoco PRIVATE SWARMNAV_WITH_TORCH=1)
endif()
