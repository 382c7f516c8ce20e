# The learned policy. Only network.cc and ppo.cc include <torch/torch.h>; they are PPO, built twice from
# one set of objects: swarmnav_train (static, for the tests) and the module libswarmnav_train.so, which
# the CLI loads only when it trains (training_module.h). swarmnav_policy (checkpoints, the Eigen forward
# pass, the planner, the 2-D vec env, the module loader) is torch-free, so the CLI, the plugin library
# and every process that does not train start without libtorch.
include(GNUInstallDirs)
add_library(swarmnav_policy STATIC
  policy_config.cc checkpoint.cc torch_archive.cc policy_weights.cc fast_policy.cc vec_env.cc policy_planner.cc
  parallel_env.cc training_module.cc)
target_link_libraries(swarmnav_policy
  PUBLIC swarmnav_eval swarmnav_planners swarmnav_world swarmnav_core Eigen3::Eigen
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_library(swarmnav_train_objects OBJECT network.cc ppo.cc import_rl_rvo.cc)
target_link_libraries(swarmnav_train_objects PUBLIC swarmnav_policy PRIVATE ${TORCH_LIBRARIES} yaml-cpp
                      nlohmann_json::nlohmann_json)
target_include_directories(swarmnav_train_objects PRIVATE ${TORCH_INCLUDE_DIRS})

add_library(swarmnav_train STATIC $<TARGET_OBJECTS:swarmnav_train_objects>)
target_link_libraries(swarmnav_train PUBLIC swarmnav_policy ${TORCH_LIBRARIES} PRIVATE yaml-cpp)
target_include_directories(swarmnav_train PUBLIC ${TORCH_INCLUDE_DIRS})

# The module holds PPO and links libtorch. It also links the torch-free libraries it needs, so it loads
# whatever the binary holds; the binary that loads it exports its symbols (src/cli), and the dynamic
# linker binds the module's calls to the binary's copies first, so both share one copy of every global
# (the MPI job's rank, size and backend among them).
add_library(swarmnav_train_module MODULE train_module_entry.cc $<TARGET_OBJECTS:swarmnav_train_objects>)
set_target_properties(swarmnav_train_module PROPERTIES OUTPUT_NAME swarmnav_train)
target_include_directories(swarmnav_train_module PRIVATE ${TORCH_INCLUDE_DIRS})
target_link_libraries(swarmnav_train_module PRIVATE swarmnav_policy ${TORCH_LIBRARIES} yaml-cpp
                      nlohmann_json::nlohmann_json)
