# `swarmnav rollout` (plugin/rollout.h). It needs the MuJoCo plugin, whose target plugin/CMakeLists.txt
# defines after src/ (target names resolve at generate time); without MuJoCo there is no rollout.
if(SWARMNAV_WITH_MUJOCO)
  list(APPEND SWARMNAV_CLI_SOURCES ${CMAKE_CURRENT_LIST_DIR}/rollout_cmd.cc ${CMAKE_CURRENT_LIST_DIR}/rollout_table_cmd.cc
       ${CMAKE_CURRENT_LIST_DIR}/plugin_brain.cc)
  list(APPEND SWARMNAV_CLI_LIBS swarmnav_plugin)
  if(SWARMNAV_WITH_TORCH)
    list(APPEND SWARMNAV_CLI_LIBS swarmnav_plugin_policy)
  endif()
  list(APPEND SWARMNAV_CLI_DEFINES SWARMNAV_ROLLOUT_LAYER=1)  # swarmnav bench: rollout + video timing
endif()
