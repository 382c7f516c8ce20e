# The target mujoco::mujoco for the pinned MuJoCo 3 (requirements.txt names the version, once):
#  1. a MuJoCo install with its CMake package, when the user points CMAKE_PREFIX_PATH at one;
#  2. else the official `mujoco` wheel in the project's Python environment (.venv/, scripts/setup.sh):
#     it carries libmujoco.so.<version> beside its Python package and the C headers in
#     mujoco.HEADERS_DIR.
# Used by the build (CMakeLists.txt) and by the installed SwarmNavConfig.cmake, which passes the
# library and headers the build was made with (SWARMNAV_MUJOCO_LIBRARY / _INCLUDE_DIR), so a project
# built against an installed SwarmNav links the same libmujoco.
function(swarmnav_find_mujoco version)
  if(TARGET mujoco::mujoco)
    return()
  endif()
  if(NOT SWARMNAV_MUJOCO_LIBRARY)
    find_package(mujoco ${version} EXACT CONFIG QUIET)
    if(mujoco_FOUND AND TARGET mujoco::mujoco)
      get_target_property(lib mujoco::mujoco LOCATION)
      get_target_property(inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
      set(SWARMNAV_MUJOCO_LIBRARY ${lib} CACHE FILEPATH "libmujoco.so of the pinned MuJoCo" FORCE)
      set(SWARMNAV_MUJOCO_INCLUDE_DIR ${inc} CACHE PATH "the directory holding mujoco/mujoco.h" FORCE)
      message(STATUS "MuJoCo ${version}: the CMake package at ${mujoco_DIR}")
      return()
    endif()
    set(python ${SWARMNAV_PYTHON})
    if(NOT python AND SKBUILD)
      set(python ${Python_EXECUTABLE})
    endif()
    if(NOT python)
      set(python ${PROJECT_SOURCE_DIR}/.venv/bin/python)
    endif()
    execute_process(
      COMMAND ${python} -c "import mujoco, os; print(mujoco.__version__); print(os.path.dirname(mujoco.__file__)); print(mujoco.HEADERS_DIR)"
      OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT rc EQUAL 0)
      message(WARNING "MuJoCo ${version}: no CMake package, and ${python} has no mujoco package (run scripts/setup.sh): ${err}")
      return()
    endif()
    string(REPLACE "\n" ";" out "${out}")
    list(GET out 0 found)
    list(GET out 1 pkg)
    list(GET out 2 headers)
    if(NOT found VERSION_EQUAL version)
      message(WARNING "MuJoCo: ${python} has mujoco ${found}, the project pins ${version} (requirements.txt; run scripts/setup.sh)")
      return()
    endif()
    get_filename_component(include ${headers} DIRECTORY)  # <include>/mujoco/mujoco.h
    set(SWARMNAV_MUJOCO_LIBRARY ${pkg}/libmujoco.so.${version} CACHE FILEPATH "libmujoco.so of the pinned MuJoCo" FORCE)
    set(SWARMNAV_MUJOCO_INCLUDE_DIR ${include} CACHE PATH "the directory holding mujoco/mujoco.h" FORCE)
    message(STATUS "MuJoCo ${version}: the wheel at ${pkg}")
  endif()
  if(NOT EXISTS ${SWARMNAV_MUJOCO_LIBRARY} OR NOT EXISTS ${SWARMNAV_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h)
    message(WARNING "MuJoCo: ${SWARMNAV_MUJOCO_LIBRARY} or ${SWARMNAV_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h is missing")
    return()
  endif()
  add_library(mujoco::mujoco SHARED IMPORTED GLOBAL)
  get_filename_component(soname ${SWARMNAV_MUJOCO_LIBRARY} NAME)
  set_target_properties(mujoco::mujoco PROPERTIES
    IMPORTED_LOCATION ${SWARMNAV_MUJOCO_LIBRARY} IMPORTED_SONAME ${soname}
    INTERFACE_INCLUDE_DIRECTORIES ${SWARMNAV_MUJOCO_INCLUDE_DIR})
endfunction()

# The version requirements.txt pins (mujoco==X.Y.Z).
function(swarmnav_pinned_mujoco_version out requirements)
  file(STRINGS ${requirements} line REGEX "^mujoco==")
  string(REGEX REPLACE "^mujoco==([0-9.]+).*" "\\1" v "${line}")
  if(NOT v)
    message(FATAL_ERROR "${requirements}: no 'mujoco==VERSION' line")
  endif()
  set(${out} ${v} PARENT_SCOPE)
endfunction()
