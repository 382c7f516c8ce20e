# The Python package `swarmnav` (python/swarmnav/*.py + the extension module swarmnav._swarmnav), built
# into ${CMAKE_BINARY_DIR}/python with nanobind from the project's Python environment (.venv/,
# requirements.txt). scripts/build.sh points .venv at it (a .pth file), so `import swarmnav` works there.
execute_process(COMMAND ${SWARMNAV_PYTHON} -m nanobind --cmake_dir OUTPUT_VARIABLE nanobind_dir
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(WARNING "python/: ${SWARMNAV_PYTHON} has no nanobind (scripts/setup.sh installs it): no Python package")
  return()
endif()
set(Python_EXECUTABLE ${SWARMNAV_PYTHON})
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(nanobind CONFIG REQUIRED PATHS ${nanobind_dir} NO_DEFAULT_PATH)
set(pkg ${CMAKE_BINARY_DIR}/python/swarmnav)
nanobind_add_module(swarmnav_python NB_STATIC module.cc)
set_target_properties(swarmnav_python PROPERTIES OUTPUT_NAME _swarmnav LIBRARY_OUTPUT_DIRECTORY ${pkg})
target_link_libraries(swarmnav_python PRIVATE swarmnav_policy swarmnav_eval swarmnav_world swarmnav_core)
if(TARGET swarmnav_plugin_policy AND TARGET swarmnav_render)  # the MuJoCo scenes as environments (the trainer's MuJoCo back-end), drawn headless
  target_link_libraries(swarmnav_python PRIVATE swarmnav_plugin_policy swarmnav_render)
  target_compile_definitions(swarmnav_python PRIVATE SWARMNAV_PYTHON_MUJOCO=1)
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmnav/*.py)
foreach(f ${sources})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${pkg}/${name} COPYONLY)
endforeach()
set(SWARMNAV_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
# `pip install .`: the module and the Python files into site-packages/swarmnav; the module finds the
# mujoco package's libmujoco beside it (site-packages/mujoco).
install(TARGETS swarmnav_python LIBRARY DESTINATION swarmnav COMPONENT python)
install(FILES ${sources} DESTINATION swarmnav COMPONENT python)
if(SKBUILD)
  set_target_properties(swarmnav_python PROPERTIES INSTALL_RPATH "$ORIGIN/../mujoco")
endif()
