# `cmake --install build --prefix P`: P/bin/swarmnav, P/lib/libswarmnav_mujoco.so, P/lib/libswarmnav_train.so,
# P/include/swarmnav/swarmnav_mujoco.h, P/share/swarmnav/{models,media/paper} (found at run time by
# core/data_path.cc from the binary's location), P/lib/cmake/SwarmNav (find_package(SwarmNav)) and
# P/lib/pkgconfig/swarmnav_mujoco.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SWARMNAV_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/swarmnav)
set(SWARMNAV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/SwarmNav)
# Installed binaries find SwarmNav's libraries beside them and the MuJoCo library they were built with
# where it is (the pinned wheel's libmujoco.so.<version>, or the MuJoCo install's).
if(SWARMNAV_MUJOCO_LIBRARY)
  get_filename_component(swarmnav_mujoco_libdir ${SWARMNAV_MUJOCO_LIBRARY} DIRECTORY)
endif()
foreach(t swarmnav swarmnav_mujoco swarmnav_train_module swarmnav_dist_mpi)
  if(TARGET ${t})
    set_target_properties(${t} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN;${swarmnav_mujoco_libdir}")
  endif()
endforeach()

set_target_properties(swarmnav PROPERTIES EXPORT_NAME swarmnav)
add_executable(SwarmNav::swarmnav ALIAS swarmnav)
install(TARGETS swarmnav EXPORT SwarmNavTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET swarmnav_dist_mpi)  # the MPI module swarmnav loads under mpirun (src/dist/job.cc)
  install(TARGETS swarmnav_dist_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
if(TARGET swarmnav_train_module)  # PPO with libtorch, loaded by `swarmnav train` (src/policy/training_module.h)
  install(TARGETS swarmnav_train_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
if(TARGET swarmnav_mujoco)
  set_target_properties(swarmnav_mujoco PROPERTIES EXPORT_NAME mujoco_plugin)
  add_library(SwarmNav::mujoco_plugin ALIAS swarmnav_mujoco)
  install(TARGETS swarmnav_mujoco EXPORT SwarmNavTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/plugin/swarmnav_mujoco.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmnav)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/swarmnav_mujoco.pc.in ${CMAKE_BINARY_DIR}/swarmnav_mujoco.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/swarmnav_mujoco.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models DESTINATION ${SWARMNAV_INSTALL_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/media/paper DESTINATION ${SWARMNAV_INSTALL_DATADIR}/media)

install(EXPORT SwarmNavTargets NAMESPACE SwarmNav:: DESTINATION ${SWARMNAV_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/SwarmNavConfig.cmake.in
  ${CMAKE_BINARY_DIR}/SwarmNavConfig.cmake INSTALL_DESTINATION ${SWARMNAV_INSTALL_CMAKEDIR}
  PATH_VARS SWARMNAV_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/SwarmNavConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/SwarmNavConfig.cmake ${CMAKE_BINARY_DIR}/SwarmNavConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/SwarmNavRegression.cmake ${CMAKE_CURRENT_LIST_DIR}/SwarmNavMujoco.cmake DESTINATION ${SWARMNAV_INSTALL_CMAKEDIR})
