# The paper's mathematics: no I/O beyond reading its YAML config, locating data files and hashing them, no MuJoCo,
# no torch; plus crash_point, the kill tests' hook that the writers in eval and policy share, and
# module_path, where the run-time modules (MPI, training) are found.
add_library(swarmnav_core STATIC
  velocity_obstacle.cc observation.cc goal_region.cc reward.cc config.cc data_path.cc file_hash.cc crash_point.cc
  module_path.cc worker_pool.cc strict_yaml.cc output_file.cc input_file.cc strict_json.cc)
include(GNUInstallDirs)
target_compile_definitions(swarmnav_core PRIVATE SWARMNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SWARMNAV_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
target_include_directories(swarmnav_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmnav_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS})
