# swarmnav CLI: main.cc plus one file per subcommand (each registers itself via SWARMNAV_COMMAND).
# Each layer that adds subcommands owns src/cli/<layer>_commands.cmake, which appends to
# SWARMNAV_CLI_SOURCES / SWARMNAV_CLI_LIBS; it is included only when that layer is built.
set(SWARMNAV_CLI_SOURCES main.cc eval_cmd.cc table2_cmd.cc generalisation_cmd.cc bench_cmd.cc bench_cases.cc planner_choice.cc schemas_cmd.cc)
set(SWARMNAV_CLI_LIBS swarmnav_core swarmnav_dist swarmnav_world swarmnav_planners swarmnav_eval CLI11::CLI11
    nlohmann_json::nlohmann_json benchmark::benchmark Threads::Threads)
set(SWARMNAV_CLI_DEFINES SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWARMNAV_VERSION="${PROJECT_VERSION}")
if(SWARMNAV_WITH_MUJOCO)
  list(APPEND SWARMNAV_CLI_DEFINES SWARMNAV_WITH_MUJOCO=1)
  list(APPEND SWARMNAV_CLI_LIBS mujoco::mujoco)
endif()
foreach(layer plot policy perception control keys sim render plugin regress gap)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}_commands.cmake)
    if(TARGET swarmnav_${layer} OR (layer STREQUAL "plugin" AND SWARMNAV_WITH_MUJOCO))
      include(${CMAKE_CURRENT_SOURCE_DIR}/${layer}_commands.cmake)
    endif()
  endif()
endforeach()
if(TARGET swarmnav_policy)
  list(APPEND SWARMNAV_CLI_DEFINES SWARMNAV_WITH_TORCH=1)
  list(APPEND SWARMNAV_CLI_LIBS swarmnav_policy)
endif()
add_executable(swarmnav ${SWARMNAV_CLI_SOURCES})
target_link_libraries(swarmnav PRIVATE ${SWARMNAV_CLI_LIBS})
target_compile_definitions(swarmnav PRIVATE ${SWARMNAV_CLI_DEFINES})
if(TARGET swarmnav_train_module)
  # libswarmnav_train.so (PPO, libtorch) is loaded by `swarmnav train` and resolves the rest of SwarmNav
  # against this binary, which therefore exports its symbols.
  set_target_properties(swarmnav PROPERTIES ENABLE_EXPORTS ON)
  add_dependencies(swarmnav swarmnav_train_module)
endif()
if(TARGET swarmnav_dist_mpi)
  add_dependencies(swarmnav swarmnav_dist_mpi)  # loaded at run time under mpirun (src/dist)
endif()
