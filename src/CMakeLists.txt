# Layers point one way; which layer links which is the table of README.md, "Layout". Listed here so that
# each layer comes after the layers it links (perception and onboard do not use policy).
# A layer directory without a CMakeLists.txt yet is skipped.
foreach(layer core dist control world planners eval plot policy perception onboard keys sim render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    if(layer STREQUAL "policy" AND NOT SWARMNAV_WITH_TORCH)
      continue()
    endif()
    if(layer STREQUAL "sim" AND NOT SWARMNAV_WITH_MUJOCO)
      continue()
    endif()
    if(layer STREQUAL "render" AND NOT SWARMNAV_WITH_RENDER)
      continue()
    endif()
    add_subdirectory(${layer})
  endif()
endforeach()

