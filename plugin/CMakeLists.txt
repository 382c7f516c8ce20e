# The SwarmNav MuJoCo plugin (included by the top-level CMakeLists.txt when MuJoCo is found).
#   swarmnav_plugin      static: config, per-car stack, brain, the MuJoCo seam (mujoco_host.cc), rollouts
#   swarmnav_mujoco      shared: libswarmnav_mujoco.so, the engine plugin swarmnav.swarm and the C ABI of swarmnav_mujoco.h
add_library(swarmnav_plugin STATIC
  plugin_config.cc swarm_brain.cc planner_factory.cc mujoco_host.cc engine_plugin.cc rollout.cc)
target_include_directories(swarmnav_plugin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmnav_plugin PUBLIC swarmnav_onboard swarmnav_keys swarmnav_sim swarmnav_perception swarmnav_control swarmnav_planners
  swarmnav_core swarmnav_dist PRIVATE swarmnav_eval nlohmann_json::nlohmann_json)

# The learned policy in the plugin (torch-free: src/policy reads checkpoints without libtorch, only its
# training module links it): swarmnav_plugin_policy holds the factory that loads
# the scene's checkpoint; libswarmnav_mujoco.so and the CLI use it.
if(TARGET swarmnav_policy)
  add_library(swarmnav_plugin_policy STATIC policy_factory.cc mujoco_vec_env.cc)
  target_link_libraries(swarmnav_plugin_policy PUBLIC swarmnav_plugin swarmnav_policy)
endif()

# The library's own code (the C ABI and its load-time registration of the engine plugin) as objects:
# libswarmnav_mujoco.so is made of them, and a test of the C ABI links them with the static layers, so
# that a process holds one copy of the plugin.
add_library(swarmnav_capi OBJECT c_api.cc)
target_link_libraries(swarmnav_capi PUBLIC swarmnav_plugin nlohmann_json::nlohmann_json mujoco::mujoco)
if(TARGET swarmnav_plugin_policy)
  target_link_libraries(swarmnav_capi PUBLIC swarmnav_plugin_policy)
  target_compile_definitions(swarmnav_capi PRIVATE SWARMNAV_WITH_TORCH=1)
endif()
add_library(swarmnav_mujoco SHARED $<TARGET_OBJECTS:swarmnav_capi>)  # registers swarmnav.swarm when loaded
target_link_libraries(swarmnav_mujoco PRIVATE swarmnav_plugin nlohmann_json::nlohmann_json PUBLIC mujoco::mujoco)
if(TARGET swarmnav_plugin_policy)
  target_link_libraries(swarmnav_mujoco PRIVATE swarmnav_plugin_policy)
endif()
target_include_directories(swarmnav_mujoco PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
