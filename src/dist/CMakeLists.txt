# The MPI job (OpenMPI): rank, size, collectives. Without MPI (SWARMNAV_WITH_MPI off) a job of one process.
add_library(swarmnav_dist STATIC job.cc)
target_include_directories(swarmnav_dist PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(swarmnav_dist PUBLIC swarmnav_core)
if(SWARMNAV_WITH_MPI)
  target_link_libraries(swarmnav_dist PRIVATE MPI::MPI_C)
  target_compile_definitions(swarmnav_dist PRIVATE SWARMNAV_WITH_MPI=1)
endif()
